#!/usr/bin/env bash
# The main job on the built-in default scene: installs what is missing, builds
# Release, and renders datasets/scenes/demo.yaml into out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
build/release/apps/pilepick/pilepick render datasets/scenes/demo.yaml --out out/demo
echo "open out/demo/overlay.png; frame.json lists every object"
