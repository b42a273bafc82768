#!/usr/bin/env bash
# Fits the blocking judge and pick ranker of a segmentation model on its own masks and
# measures the pair on the tuning piles; optionally trains the model first and refits the
# judge of the true masks. A network is only judged fairly with a judge fitted on its own
# masks: the judge learns the masks as they are, borders and all. docs/models.md tells the
# recipe and what the committed models measured.
#
# The committed network judge:
#   tools/train-model.sh datasets/models/pick-seen-px.pt datasets/models/blocking-net.json
# A new model, trained first, with its own judge:
#   tools/train-model.sh --train configs/train/NEW.yaml data/models/NEW.pt data/models/NEW-judge.json
# Both judges, the true masks' one too:
#   tools/train-model.sh --oracle-judge datasets/models/blocking-oracle.json \
#       datasets/models/pick-seen-px.pt datasets/models/blocking-net.json
#
# Paths are relative to the top of the source tree; pilepick must be built
# (tools/run-demo.sh builds it). About an hour and a half on two cores the first time (more
# with --train or --oracle-judge), most of it dropping piles; the piles are saved under
# WORK/piles (default out/train-model/piles) and read back by later runs.
set -euo pipefail

usage() {
  echo "usage: tools/train-model.sh [--train CONFIG.yaml] [--oracle-judge FILE.json] [--work DIR] MODEL.pt JUDGE.json" >&2
  exit 2
}

train_config="" oracle_judge="" work=out/train-model
while [[ $# -gt 0 ]]; do
  case $1 in
    --train) [[ $# -ge 2 ]] || usage; train_config=$2; shift 2 ;;
    --oracle-judge) [[ $# -ge 2 ]] || usage; oracle_judge=$2; shift 2 ;;
    --work) [[ $# -ge 2 ]] || usage; work=$2; shift 2 ;;
    -h | --help) usage ;;
    -*) echo "train-model.sh: unknown option $1" >&2; usage ;;
    *) break ;;
  esac
done
[[ $# -eq 2 ]] || usage
model=$1 judge=$2

cd "$(dirname "$0")/.."
P=build/release/apps/pilepick/pilepick
[[ -x $P ]] || { echo "train-model.sh: $P is not built (tools/run-demo.sh builds it)" >&2; exit 1; }

# The judge's piles: 3600 piles of blocking-train's seed, another seed than the tuning piles
# (decisions-val*) and thesis-test, in four runs of 900 so that each can be read back alone.
# Piles 0..1799 (the first two) and 1800..3599 (the last two) are the halves for the ranker.
half_a=(configs/eval/blocking-train-seen.yaml configs/eval/blocking-train-seen-3.yaml)
half_b=(configs/eval/blocking-train-seen-2.yaml configs/eval/blocking-train-seen-4.yaml)
# The committed recipes. The judge: 1500 boosted trees, and only the pairs whose two segments
# both score 0.5 or more, since in most pairs with a doubtful segment that segment is no true
# object, and those pairs teach the detector's mistakes rather than how objects lie. The
# ranker: 600 trees over the candidate picks' measurements.
judge_recipe=(--segmenter net --trees 1500 --depth 6 --rate 0.02 --row-share 0.7 --min-score 0.5)
ranker_recipe=(--trees 600 --depth 5 --rate 0.01 --row-share 0.7)

name=$(basename "$model" .pt)
run=$work/$name
piles=$work/piles
mkdir -p "$run" "$piles"

# eval-decisions on a config's piles: dropped and saved the first time (the drop is most of
# a run's time), read back after that, which gives the same records byte for byte.
decide() {
  local config=$1 out=$2 saved
  shift 2
  saved=$piles/$(basename "$config" .yaml)
  if [[ -d $saved/piles ]]; then
    "$P" eval-decisions --config "$config" --piles-from "$saved" --out "$out" "$@"
  else
    "$P" eval-decisions --config "$config" --scenes --out "$out" "$@"
    mkdir -p "$saved"
    mv "$out/piles" "$saved/piles"
  fi
}

# 1. The network, when a training config is given. --resume: training takes hours, and a
#    run that was stopped goes on from its last epoch.
if [[ -n $train_config ]]; then
  written=$(sed -n 's/^model: *//p' "$train_config")
  [[ $written == "$model" ]] || {
    echo "train-model.sh: $train_config writes its model to '$written', not '$model'" >&2
    exit 2
  }
  "$P" train --config "$train_config" --resume
fi
[[ -f $model ]] || { echo "train-model.sh: no model file $model" >&2; exit 2; }

# 2. The true masks' judge, when asked: a perceptron of 16 tanh units on the oracle's pairs
#    of blocking-train and blocking-train-2 (the same 3600 piles). It does not depend on the
#    network, but these configs also run their own network, whose pairs go unused here.
if [[ -n $oracle_judge ]]; then
  for config in configs/eval/blocking-train.yaml configs/eval/blocking-train-2.yaml; do
    decide "$config" "$work/oracle/$(basename "$config" .yaml)" --pairs
  done
  "$P" train-blocking --segmenter oracle --out "$oracle_judge" \
    --pairs "$work/oracle/blocking-train/blocking_pairs.csv" "$work/oracle/blocking-train-2/blocking_pairs.csv"
fi

# 3. Every candidate blocking pair of the 3600 piles, seen with this network's masks, with
#    whether the true meshes agree.
tables_a=() tables_b=()
for config in "${half_a[@]}"; do
  decide "$config" "$run/pairs/$(basename "$config" .yaml)" --pairs --model "$model"
  tables_a+=("$run/pairs/$(basename "$config" .yaml)/blocking_pairs.csv")
done
for config in "${half_b[@]}"; do
  decide "$config" "$run/pairs/$(basename "$config" .yaml)" --pairs --model "$model"
  tables_b+=("$run/pairs/$(basename "$config" .yaml)/blocking_pairs.csv")
done

# 4. The judge of all 3600 piles, and one judge per half. The ranker must learn from picks
#    made by a judge that had not seen the piles, as in use: picks decided in-sample are
#    surer than any the robot will meet.
"$P" train-blocking --pairs "${tables_a[@]}" "${tables_b[@]}" "${judge_recipe[@]}" --out "$run/judge.json"
"$P" train-blocking --pairs "${tables_a[@]}" "${judge_recipe[@]}" --out "$run/judge-a.json"
"$P" train-blocking --pairs "${tables_b[@]}" "${judge_recipe[@]}" --out "$run/judge-b.json"

# 5. Each half decided by the other half's judge; the records hold every candidate pick with
#    whether taking it would have been right.
records=()
for config in "${half_a[@]}"; do
  decide "$config" "$run/picks/$(basename "$config" .yaml)" --model "$model" --blocking-model "net=$run/judge-b.json"
  records+=("$run/picks/$(basename "$config" .yaml)/decisions_piles.jsonl")
done
for config in "${half_b[@]}"; do
  decide "$config" "$run/picks/$(basename "$config" .yaml)" --model "$model" --blocking-model "net=$run/judge-a.json"
  records+=("$run/picks/$(basename "$config" .yaml)/decisions_piles.jsonl")
done

# 6. The pick ranker, fitted on both halves' candidates (the records' net rows) and written
#    into the judge of all 3600 piles; only then is JUDGE replaced, so a run that fails
#    half-way leaves it as it was.
"$P" train-picks --records "${records[@]}" --judge "$run/judge.json" "${ranker_recipe[@]}" --out "$run/judge.json"
mkdir -p "$(dirname "$judge")"
cp "$run/judge.json" "$judge"

# 7. The model and its judge on the tuning piles, which neither has seen. thesis-test stays
#    for the figures reported once a model is adopted:
#    pilepick eval-decisions --config configs/eval/thesis-test.yaml --model MODEL --blocking-model net=JUDGE --out DIR
decide configs/eval/decisions-val-300.yaml "$run/decisions-val-300" --model "$model" --blocking-model "net=$judge"
echo "judge: $judge; decisions on decisions-val-300: $run/decisions-val-300/decisions_eval.md"
