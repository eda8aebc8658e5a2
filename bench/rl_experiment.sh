#!/bin/sh
# The learned-scheduling experiment of docs/rl.md, end to end: mesh sets,
# training of all seven configurations (curves in one CSV and one SVG, one
# policy file each), then fixed vs random vs every learned policy on the
# held-out test set. Heavy: run it alone, under nice.
# Usage: bench/rl_experiment.sh NINETY_BINARY OUT_DIR [STEPS] [RUNS] [LR] [SEEDS]
set -eu
N=$1
OUT=$2
STEPS=${3:-5000}
RUNS=${4:-3}
LR=${5:-0.01}
SEEDS=${6:-3}
HERE=$(dirname "$0")
"$HERE/rl_make_sets.sh" "$N" "$OUT/sets"
nice -n 10 "$N" train --algo all --meshes "$OUT/sets/train" --steps "$STEPS" --runs "$RUNS" --seed 1 --lr "$LR" \
  -o "$OUT/policy.json" --curves "$OUT/curves.csv" --plot "$OUT/curves.svg" | tee "$OUT/train.txt"
SCHEDULES=fixed,random
for a in actor-critic sarsa-softmax sarsa-eps-const sarsa-eps-decay q-softmax q-eps-const q-eps-decay; do
  SCHEDULES="$SCHEDULES,$OUT/policy-$a.json"
done
nice -n 10 "$N" eval --schedules "$SCHEDULES" --meshes "$OUT/sets/test" --seeds "$SEEDS" --json "$OUT/eval.json" | tee "$OUT/eval.txt"
