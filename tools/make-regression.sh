#!/usr/bin/env bash
# Remakes the regression frames of datasets/regression/ from their scenes: the cloud,
# camera and masks that `perceive` fuses, and the expected segments.json and
# occlusion.json. Run it only when a change of behaviour is intended, and read the diff.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${PILEPICK:-build/release/apps/pilepick/pilepick}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for scene in datasets/regression/scenes/*.yaml; do
  name=$(basename "$scene" .yaml)
  dir=datasets/regression/$name
  mkdir -p "$dir/expected"
  "$exe" perceive "$scene" --segmenter oracle --out "$scratch/$name-scene" > /dev/null
  cp "$scratch/$name-scene/cloud.pcd" "$scratch/$name-scene/camera.yaml" "$dir/"
  cp "$scratch/$name-scene/instances.json" "$dir/masks.json"
  "$exe" perceive --cloud "$dir/cloud.pcd" --camera "$dir/camera.yaml" --masks "$dir/masks.json" --out "$scratch/$name" > /dev/null
  cp "$scratch/$name/segments.json" "$scratch/$name/occlusion.json" "$dir/expected/"
  echo "$dir"
done
