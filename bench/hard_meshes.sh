#!/usr/bin/env bash
# Scan-like inputs far worse than the data set: marching-cubes isosurfaces
# (slivers below 0.1 degree, half the triangles obtuse), a jittered
# subdivision, open meshes with holes. Generates them, remeshes each with the
# default limits, verifies the written file, and prints one line per mesh.
# usage: bench/hard_meshes.sh [SIZE] [TIME_LIMIT]   (defaults 30000 triangles, 120 s)
set -euo pipefail
cd "$(dirname "$0")/.."
size=${1:-30000}
limit=${2:-120}
bin=${NINETY:-./build/ninety}  # the binary to measure
extra=${NINETY_ARGS:-}          # more remesh options, e.g. "--schedule fixed"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
$bin gen sphere --size "$size" --seed 2 -o "$dir/mc_sphere.obj" >/dev/null
$bin gen torus --size "$size" --seed 2 -o "$dir/mc_torus.obj" >/dev/null
$bin gen blobs --size "$size" --seed 2 -o "$dir/mc_blobs.obj" >/dev/null
$bin gen gyroid --size "$size" --seed 2 -o "$dir/mc_gyroid.obj" >/dev/null
$bin gen sphere --size "$size" --seed 3 --jitter 0.3 -o "$dir/mc_sphere_jitter.obj" >/dev/null
$bin gen subdivide --input data/fd_femur.obj --size "$size" --jitter 0.25 -o "$dir/femur_subdiv_jitter.obj" >/dev/null
$bin gen planar-holes --size "$size" -o "$dir/planar_holes.obj" >/dev/null
$bin gen hemisphere --size "$size" -o "$dir/hemisphere.obj" >/dev/null
$bin gen cylinder --size "$size" -o "$dir/cylinder.obj" >/dev/null
printf "| mesh | F in | obtuse in | min angle in | obtuse out | V in -> out | passes | seconds | stop | contract |\n|---|---|---|---|---|---|---|---|---|---|\n"
for f in "$dir"/*.obj; do
  case "$f" in *.out.obj) continue ;; esac
  n=$(basename "$f" .obj)
  $bin remesh "$f" -o "$dir/$n.out.obj" --report "$dir/$n.json" --quiet --time-limit "$limit" $extra >/dev/null 2>&1 || true
  # check exits 1 when obtuse triangles are left; the verdict says what failed.
  verdict=$({ $bin check "$f" "$dir/$n.out.obj" --json || true; } | python3 -c "
import json, sys
c = json.load(sys.stdin)
rest_ok = c['faces_below_min_angle'] == 0 and c['max_distance_to_input'] < 1e-6 and len(c['violations']) == min(c['faces_above_max_angle'], 5)
print('holds' if c['ok'] else ('holds but for the obtuse left (max %.3f)' % c['max_angle']) if rest_ok else 'BROKEN: ' + '; '.join(c['violations'][:2]))")
  python3 - "$dir/$n.json" "$n" "$verdict" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"| {sys.argv[2]} | {r['faces_in']} | {r['obtuse_in']} ({100*r['obtuse_in']/r['faces_in']:.0f}%) | {r['min_angle_in']:.3f} | "
      f"{r['obtuse_out']} | {r['vertices_in']} -> {r['vertices_out']} ({100*(r['vertices_out']/r['vertices_in']-1):+.1f}%) | "
      f"{r['passes']} | {r['seconds']:.1f} | {r['stop_reason']} | {sys.argv[3]} |")
PY
done
