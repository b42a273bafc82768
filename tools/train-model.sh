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
# (tools/run-demo.sh builds it). About two hours on two cores the first time (more
# with --train or --oracle-judge), most of it dropping piles; the piles are saved under
# WORK/piles (default out/train-model/piles), one file per pile named by its index, and read
# back by later runs and by any part of a run that covers piles already dropped. A run
# started again with the same arguments skips the parts that ended before (see decide()).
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

# The judge's piles, as NAME:FIRST:COUNT (configs/eval/NAME.yaml, given to eval-decisions as
# --first-pile and --piles): piles 0..3599 of blocking-train, dropped and noise-free, in four
# parts of 900, and piles 0..1199 of blocking-train-arranged, objects as people leave them
# seen through depth noise, in two of 600; both have seeds of their own, not the tuning
# piles' (decisions-val*, decisions-tune-arranged) nor thesis-test's. The halves for the
# ranker each take half of both. The configs also decide with the true masks; only the
# `net` rows of their tables and records are read here.
half_a=(blocking-train:0:900 blocking-train:900:900 blocking-train-arranged:0:600)
half_b=(blocking-train:1800:900 blocking-train:2700:900 blocking-train-arranged:600:600)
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

# What a part's records depend on: the program, the config, the piles and the files its
# arguments name (the model, a judge given as net=FILE).
stamp() {
  local a f
  sha256sum "$P" "$1" | cut -d' ' -f1
  shift
  echo "$*"
  for a in "$@"; do
    f=${a#*=}
    [[ -f $f ]] && sha256sum "$f" | cut -d' ' -f1
  done
  return 0
}

# eval-decisions on piles FIRST..FIRST+COUNT-1 of configs/eval/NAME.yaml (PART is
# NAME:FIRST:COUNT): dropped and saved the first time (the drop is most of a run's time),
# read back once every pile of the part is saved, which gives the same records byte for
# byte. A config's piles are kept in one folder, each file named by the pile's index, so
# parts that overlap (the oracle's two of 1800 and the network's four of 900) drop each pile
# once. A part that ended is marked with the stamp of what it ran: a run stopped half-way
# (each part takes from minutes to half an hour) goes on from the first part not done, and a
# part whose program, model or judge changed runs again.
decide() {
  local part=$1 out=$2 config piles_part saved first count k done_stamp
  shift 2
  config=configs/eval/${part%%:*}.yaml piles_part=${part#*:}
  first=${piles_part%:*} count=${piles_part#*:}
  saved=$piles/${part%%:*}
  done_stamp=$(stamp "$config" "$piles_part" "$@")
  if [[ -f $out/part.done && $(cat "$out/part.done") == "$done_stamp" ]]; then
    echo "train-model.sh: $out is done already"
    return
  fi
  rm -rf "$out"
  local from=(--piles-from "$saved")
  for ((k = first; k < first + count; ++k)); do
    [[ -f $(printf '%s/piles/pile_%03d.yaml' "$saved" "$k") ]] || { from=(--scenes); break; }
  done
  "$P" eval-decisions --config "$config" --first-pile "$first" --piles "$count" "${from[@]}" --out "$out" "$@"
  if [[ ${from[0]} == --scenes ]]; then
    mkdir -p "$saved/piles"
    find "$out/piles" -maxdepth 1 -name 'pile_*.yaml' -exec mv -f -t "$saved/piles" {} +
    rmdir "$out/piles"
  fi
  echo "$done_stamp" > "$out/part.done"
}

# The output folder of a part NAME:FIRST:COUNT: PREFIX/NAME-FIRST-COUNT.
part_dir() { echo "$1/${2//:/-}"; }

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
#    of blocking-train's 3600 piles, in two parts of 1800 as the committed judge learned
#    them. It does not depend on the network, but the config also runs the default network,
#    whose pairs go unused here.
if [[ -n $oracle_judge ]]; then
  oracle_tables=()
  for part in blocking-train:0:1800 blocking-train:1800:1800; do
    decide "$part" "$(part_dir "$work/oracle" "$part")" --pairs
    oracle_tables+=("$(part_dir "$work/oracle" "$part")/blocking_pairs.csv")
  done
  "$P" train-blocking --segmenter oracle --out "$oracle_judge" --pairs "${oracle_tables[@]}"
fi

# 3. Every candidate blocking pair of the judge's 4800 piles, seen with this network's masks,
#    with whether the true meshes agree.
tables_a=() tables_b=()
for part in "${half_a[@]}"; do
  decide "$part" "$(part_dir "$run/pairs" "$part")" --pairs --model "$model"
  tables_a+=("$(part_dir "$run/pairs" "$part")/blocking_pairs.csv")
done
for part in "${half_b[@]}"; do
  decide "$part" "$(part_dir "$run/pairs" "$part")" --pairs --model "$model"
  tables_b+=("$(part_dir "$run/pairs" "$part")/blocking_pairs.csv")
done

# 4. The judge of all 4800 piles, and one judge per half. The ranker must learn from picks
#    made by a judge that had not seen the piles, as in use: picks decided in-sample are
#    surer than any the robot will meet.
"$P" train-blocking --pairs "${tables_a[@]}" "${tables_b[@]}" "${judge_recipe[@]}" --out "$run/judge.json"
"$P" train-blocking --pairs "${tables_a[@]}" "${judge_recipe[@]}" --out "$run/judge-a.json"
"$P" train-blocking --pairs "${tables_b[@]}" "${judge_recipe[@]}" --out "$run/judge-b.json"

# 5. Each half decided by the other half's judge; the records hold every candidate pick with
#    whether taking it would have been right.
records=()
for part in "${half_a[@]}"; do
  decide "$part" "$(part_dir "$run/picks" "$part")" --model "$model" --blocking-model "net=$run/judge-b.json"
  records+=("$(part_dir "$run/picks" "$part")/decisions_piles.jsonl")
done
for part in "${half_b[@]}"; do
  decide "$part" "$(part_dir "$run/picks" "$part")" --model "$model" --blocking-model "net=$run/judge-a.json"
  records+=("$(part_dir "$run/picks" "$part")/decisions_piles.jsonl")
done

# 6. The pick ranker, fitted on both halves' candidates (the records' net rows) and written
#    into the judge of all 4800 piles; only then is JUDGE replaced, so a run that fails
#    half-way leaves it as it was.
"$P" train-picks --records "${records[@]}" --judge "$run/judge.json" "${ranker_recipe[@]}" --out "$run/judge.json"
mkdir -p "$(dirname "$judge")"
cp "$run/judge.json" "$judge"

# 7. The model and its judge on the tuning piles, which neither has seen. thesis-test stays
#    for the figures reported once a model is adopted:
#    pilepick eval-decisions --config configs/eval/thesis-test.yaml --model MODEL --blocking-model net=JUDGE --out DIR
#    decisions-val-300:0:300 is the config's own piles.
decide decisions-val-300:0:300 "$run/decisions-val-300" --model "$model" --blocking-model "net=$judge"
echo "judge: $judge; decisions on decisions-val-300: $run/decisions-val-300/decisions_eval.md"
