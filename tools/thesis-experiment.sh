#!/usr/bin/env bash
# The thesis experiment end to end: datasets, both models, their evaluation on
# thesis-test, the model perception runs, the learned blocking judges and the
# decision-maker's accuracy. About four hours on two cores, most of it
# training; the dataset and training steps resume.
#   tools/thesis-experiment.sh            (after tools/run-demo.sh has built pilepick)
set -euo pipefail
cd "$(dirname "$0")/.."
pilepick=build/release/apps/pilepick/pilepick
for set in thesis-train thesis-test; do
  $pilepick dataset generate --config configs/datagen/$set.yaml --out data/$set --resume
done
for model in full visible; do
  $pilepick train --config configs/train/$model.yaml --resume
  $pilepick segment data/thesis-test --model datasets/models/$model.pt --out data/eval-$model
  $pilepick eval --pred data/eval-$model/predictions.json --gt data/thesis-test/coco_test.json \
    --annotation $model --out data/eval-$model
done
# The model perception runs: the full model tuned on thesis-train and crowded-train together,
# then on 3000 crowded piles.
$pilepick dataset generate --config configs/datagen/crowded-train.yaml --out data/crowded-train --resume
$pilepick train --config configs/train/pick-1.yaml --resume
$pilepick dataset generate --config configs/datagen/crowded-train-2.yaml --out data/crowded-train-2 --resume
$pilepick train --config configs/train/pick.yaml --resume
$pilepick segment data/thesis-test --model datasets/models/pick.pt --out data/eval-pick
$pilepick eval --pred data/eval-pick/predictions.json --gt data/thesis-test/coco_test.json --out data/eval-pick
# The learned blocking judges: every candidate blocking pair of simulated piles with the
# truth of their meshes, one judge per segmenter; then the decision-maker on thesis-test.
# Both judges learn from the same 3600 piles: the oracle's is a perceptron, the network's
# 1500 boosted trees.
$pilepick eval-decisions --config configs/eval/blocking-train.yaml --first-pile 0 --pairs --out data/blocking-train
$pilepick eval-decisions --config configs/eval/blocking-train.yaml --first-pile 1800 --pairs --out data/blocking-train-2
$pilepick train-blocking --pairs data/blocking-train/blocking_pairs.csv data/blocking-train-2/blocking_pairs.csv \
  --segmenter oracle --out datasets/models/blocking-oracle.json
$pilepick train-blocking --pairs data/blocking-train/blocking_pairs.csv data/blocking-train-2/blocking_pairs.csv \
  --segmenter net --trees 1500 --depth 6 --rate 0.02 --row-share 0.7 \
  --out datasets/models/blocking-net.json
$pilepick eval-decisions --config configs/eval/thesis-test.yaml --out data/decisions-test
