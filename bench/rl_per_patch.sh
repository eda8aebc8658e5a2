#!/bin/sh
# The per-patch scheduler experiment of docs/rl.md ("Per-patch scheduler"):
# mesh sets, the two trainings (bench/rl_policies/per-patch.json and
# per-patch-balance.json), the selection between them on the training
# meshes, and the held-out comparison with fixed, random, the global
# actor-critic policy and the random per-patch control. Heavy: run it
# alone, under nice (about 5 + 5 + 1 + 6 + 10 minutes on one core).
# Usage: bench/rl_per_patch.sh NINETY_BINARY OUT_DIR
set -eu
N=$1
OUT=$2
HERE=$(dirname "$0")
[ -d "$OUT/sets/test" ] || "$HERE/rl_make_sets.sh" "$N" "$OUT/sets"
nice -n 19 "$N" train --algo per-patch --meshes "$OUT/sets/train" --steps 20000 --seed 1 \
  -o "$OUT/per-patch.json" | tee "$OUT/train-per-patch.txt"
nice -n 19 "$N" train --algo per-patch --meshes "$OUT/sets/train" --steps 30000 --seed 2 --balance-cost 0.3 \
  -o "$OUT/per-patch-balance.json" | tee "$OUT/train-per-patch-balance.txt"
nice -n 19 "$N" eval --schedules "$OUT/per-patch.json,$OUT/per-patch-balance.json" --meshes "$OUT/sets/train" \
  --seeds 2 --json "$OUT/select-train.json" | tee "$OUT/select-train.txt"
nice -n 19 "$N" eval --schedules "fixed,random,$HERE/rl_policies/actor-critic.json,patch-random,$OUT/per-patch.json,$OUT/per-patch-balance.json" \
  --meshes "$OUT/sets/test" --seeds 8 --json "$OUT/eval-test.json" | tee "$OUT/eval-test.txt"
# Training-seed replicates of per-patch (another 10 minutes).
for s in 3 4; do
  nice -n 19 "$N" train --algo per-patch --meshes "$OUT/sets/train" --steps 20000 --seed $s \
    -o "$OUT/per-patch-seed$s.json" | tee "$OUT/train-per-patch-seed$s.txt"
done
nice -n 19 "$N" eval --schedules "$OUT/per-patch-seed3.json,$OUT/per-patch-seed4.json" \
  --meshes "$OUT/sets/test" --seeds 8 --json "$OUT/eval-replicates.json" | tee "$OUT/eval-replicates.txt"
