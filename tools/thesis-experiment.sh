#!/usr/bin/env bash
# The thesis experiment end to end: datasets, both models, their evaluation on
# thesis-test, then the model perception runs. About three hours on two cores, most of it
# training; each step resumes.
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
# The model perception runs: the full model tuned on thesis-train and crowded-train together.
$pilepick dataset generate --config configs/datagen/crowded-train.yaml --out data/crowded-train --resume
$pilepick train --config configs/train/pick.yaml --resume
$pilepick segment data/thesis-test --model datasets/models/pick.pt --out data/eval-pick
$pilepick eval --pred data/eval-pick/predictions.json --gt data/thesis-test/coco_test.json --out data/eval-pick
