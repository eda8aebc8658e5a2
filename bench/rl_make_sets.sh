#!/bin/sh
# Builds the learned-scheduling mesh sets (deterministic, from the generator):
#   DIR/train: small marching-cubes meshes (sphere, torus, blobs; seeds 1-4,
#              ~800 triangles), jittered midpoint subdivisions of coarse
#              ones (seeds 1-2), open and planar meshes (planar domains with
#              holes, hemispheres, cylinders; seeds 1-2), plus gargoyle from
#              the shared data set;
#   DIR/test:  the same kinds with seeds never used in training (21-25, 21,
#              21-22);
#   DIR/validation: the same kinds with seeds used neither in training nor
#              in test (41-45, 41, 41-42), to choose between trained policies
#              without looking at the test set.
# OPEN=0 leaves the open and planar kinds out (the sets of the experiments
# before 2026-12-14, evening).
# On all of them the fixed order gets stuck within the step budget more
# often than not. Usage: bench/rl_make_sets.sh NINETY_BINARY DIR
set -eu
N=$1
DIR=$2
mkdir -p "$DIR/train" "$DIR/test" "$DIR/validation"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
make_set() {  # set, marching-cubes seeds, subdivision seeds, open-mesh seeds
  for k in sphere torus blobs; do
    for s in $2; do "$N" gen $k --size 800 --seed $s -o "$DIR/$1/mc_${k}_$s.obj" >/dev/null; done
    for s in $3; do
      "$N" gen $k --size 200 --seed $s -o "$TMP/base.obj" >/dev/null
      "$N" gen subdivide --input "$TMP/base.obj" --size 800 --jitter 0.15 --seed $s -o "$DIR/$1/sub_${k}_$s.obj" >/dev/null
    done
  done
  [ "${OPEN:-1}" = 1 ] || return 0
  for k in planar-holes hemisphere cylinder; do
    for s in $4; do "$N" gen $k --size 800 --seed $s -o "$DIR/$1/open_${k}_$s.obj" >/dev/null; done
  done
}
make_set train "1 2 3 4" "1 2" "1 2"
make_set test "21 22 23 24 25" "21" "21 22"
make_set validation "41 42 43 44 45" "41" "41 42"
GARGOYLE=${GARGOYLE:-$(dirname "$0")/../../shared/data/meshimp/gargoyle.obj}
if [ -f "$GARGOYLE" ]; then cp "$GARGOYLE" "$DIR/train/gargoyle.obj"; else echo "no gargoyle at $GARGOYLE: training set without it" >&2; fi
ls "$DIR/train" | wc -l | sed 's/^/train meshes: /'
ls "$DIR/test" | wc -l | sed 's/^/test meshes: /'
ls "$DIR/validation" | wc -l | sed 's/^/validation meshes: /'
