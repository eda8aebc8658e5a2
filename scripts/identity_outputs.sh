#!/usr/bin/env bash
# Prints one checksum line per output of a fixed set of runs: the MeshImp data set, the real
# meshes, generated meshes and kiss 1M. A refactor that changes no behaviour prints the same
# lines before and after (diff the two files).
#   scripts/identity_outputs.sh NINETY_BINARY OUT_DIR > sums.txt
set -euo pipefail
ninety=$1; out=$2; shared=${SHARED:-$(cd "$(dirname "$0")/../.." && pwd)/shared}
mkdir -p "$out"
run() {  # name input [options...]
  local name=$1 in=$2; shift 2
  "$ninety" remesh "$in" -o "$out/$name.obj" --threads 2 --quiet "$@" >/dev/null 2>&1 || true
  echo "$(md5sum < "$out/$name.obj" | cut -c1-32) $name"
}
for f in "$shared"/data/meshimp/*.obj; do run "meshimp_$(basename "$f" .obj)" "$f"; done
for f in "$shared"/data/real/*.obj "$shared"/data/real/*.off; do
  run "real_$(basename "${f%.*}")" "$f" --max-passes 12
done
for kind in sphere torus blobs gyroid planar-holes hemisphere cylinder; do
  "$ninety" gen "$kind" --size 30000 --seed 2 -o "$out/gen_$kind.ply" >/dev/null
  run "gen_$kind" "$out/gen_$kind.ply"
done
"$ninety" gen hemisphere --size 30000 --holes 20 --seed 3 -o "$out/gen_holes.ply" >/dev/null
run gen_holes "$out/gen_holes.ply" --max-passes 20
"$ninety" gen subdivide --input "$shared/data/meshimp/dr_kiss.obj" --size 1000000 --jitter 0.05 \
  -o "$out/kiss_1m.ply" >/dev/null
run kiss_1m "$out/kiss_1m.ply"
