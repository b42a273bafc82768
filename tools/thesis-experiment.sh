#!/usr/bin/env bash
# The thesis experiment end to end: datasets, both models, their evaluation on
# thesis-test, the model perception runs, the learned blocking judges and the
# decision-maker's accuracy. Several hours on two cores, most of it training and
# dropping piles; the dataset and training steps resume.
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
# Towards the model perception runs: the full model tuned on thesis-train and crowded-train
# together, then on 3000 crowded piles (pick.pt).
$pilepick dataset generate --config configs/datagen/crowded-train.yaml --out data/crowded-train --resume
$pilepick train --config configs/train/pick-1.yaml --resume
$pilepick dataset generate --config configs/datagen/crowded-train-2.yaml --out data/crowded-train-2 --resume
$pilepick train --config configs/train/pick.yaml --resume
$pilepick segment data/thesis-test --model datasets/models/pick.pt --out data/eval-pick
$pilepick eval --pred data/eval-pick/predictions.json --gt data/thesis-test/coco_test.json --out data/eval-pick
# pick.pt's seen head, on 3000 crowded piles pick.pt never saw, then the seen head that also
# looks at the pixels. Its seen masks are scored against the visible truth too.
$pilepick dataset generate --config configs/datagen/crowded-train-3.yaml --out data/crowded-train-3 --resume
$pilepick train --config configs/train/pick-seen.yaml --resume
$pilepick train --config configs/train/pick-seen-px.yaml --resume
$pilepick segment data/thesis-test --model datasets/models/pick-seen-px.pt --out data/eval-pick-seen-px
$pilepick eval --pred data/eval-pick-seen-px/predictions.json --gt data/thesis-test/coco_test.json --out data/eval-pick-seen-px
$pilepick eval --pred data/eval-pick-seen-px/predictions.json --gt data/thesis-test/coco_test.json \
  --annotation visible --out data/eval-pick-seen-px-visible
# The model perception runs: that model tuned whole on piles as people leave them, half of
# them through noisy depth.
$pilepick dataset generate --config configs/datagen/arranged-train.yaml --out data/arranged-train --resume
$pilepick train --config configs/train/pick-arranged.yaml --resume
$pilepick segment data/thesis-test --model datasets/models/pick-arranged.pt --out data/eval-pick-arranged
$pilepick eval --pred data/eval-pick-arranged/predictions.json --gt data/thesis-test/coco_test.json --out data/eval-pick-arranged
$pilepick eval --pred data/eval-pick-arranged/predictions.json --gt data/thesis-test/coco_test.json \
  --annotation visible --out data/eval-pick-arranged-visible
# The learned blocking judges, one per segmenter, from the true shapes of 3600 simulated
# piles: the oracle's a perceptron, the network's (on its own masks) boosted trees with a
# pick ranker. Then the decision-maker on thesis-test.
tools/train-model.sh --oracle-judge datasets/models/blocking-oracle.json --work data/train-model \
  datasets/models/pick-arranged.pt datasets/models/blocking-net.json
$pilepick eval-decisions --config configs/eval/thesis-test.yaml --out data/decisions-test
