#!/bin/sh
# The experiment of docs/rl.md, last section: per-patch policies for
# training seeds 2-5 (seed 1 is bench/rl_policies/per-patch-engine-2026-12-14b.json),
# their ensemble, the choice between them and softmax read-outs on the
# validation set, then the held-out comparison of the chosen schedules with
# fixed, random and patch-random. Heavy: run it alone, under nice (about
# 4 x 4 minutes of training and 15 minutes of evaluation on one core).
# Usage: bench/rl_seeds_ensemble.sh NINETY_BINARY OUT_DIR
set -eu
N=$1
OUT=$2
HERE=$(dirname "$0")
[ -d "$OUT/sets/validation" ] || "$HERE/rl_make_sets.sh" "$N" "$OUT/sets"
S1=$HERE/rl_policies/per-patch-engine-2026-12-14b.json
for s in 2 3 4 5; do
  nice -n 19 "$N" train --algo per-patch --meshes "$OUT/sets/train" --steps 20000 --seed $s --quiet \
    -o "$OUT/pp-seed$s.json" | tee "$OUT/train-seed$s.txt"
done
nice -n 19 "$N" average "$S1" "$OUT/pp-seed2.json" "$OUT/pp-seed3.json" "$OUT/pp-seed4.json" "$OUT/pp-seed5.json" \
  -o "$OUT/pp-avg5.json"
A=$OUT/pp-avg5.json
# Validation: the choice (most solved, ties by fewer obtuse left).
nice -n 19 "$N" eval --schedules "fixed,random,patch-random,$S1,$OUT/pp-seed2.json,$OUT/pp-seed3.json,$OUT/pp-seed4.json,$OUT/pp-seed5.json,$A,$A@softmax=0.02,$A@softmax=0.05,$A@softmax=0.1,$A@softmax=0.2,$A@softmax=0.5,$S1@softmax=0.05" \
  --meshes "$OUT/sets/validation" --seeds 8 --json "$OUT/validation.json" | tee "$OUT/validation.txt"
python3 "$HERE/rl_paired.py" "$OUT/validation.json" --against fixed,random | tee "$OUT/validation-paired.txt"
# Held-out test: the chosen schedule and the others decided on before.
nice -n 19 "$N" eval --schedules "fixed,random,$A@softmax=0.2,$A,$OUT/pp-seed2.json,patch-random,$A@softmax=0.05,$A@softmax=0.1" \
  --meshes "$OUT/sets/test" --seeds 8 --json "$OUT/test.json" | tee "$OUT/test.txt"
python3 "$HERE/rl_paired.py" "$OUT/test.json" --against fixed,random | tee "$OUT/test-paired.txt"
