#!/usr/bin/env bash
# The main job on the built-in default scene: installs what is missing, builds
# Release, renders datasets/scenes/demo.yaml into out/demo/, drops and renders a
# simulated pile (out/pile/), generates the smoke dataset with its statistics
# (out/smoke/), makes a small dataset from rendered photos with the 2D cut-and-paste tool
# (out/paste/), segments the default scene with the trained model (out/segment/),
# perceives it with the learned masks (out/perceive/: 3D segments, occlusion graph,
# OctoMap), decides how to fetch the bowl (out/decide/), plans the gripper's
# collision-free motion for that decision (out/plan/), draws the OctoMap with the plan
# (out/view/: a tiled PNG and a 3D page) and runs the closed loop on the default scene in
# Bullet until the bowl is out or the loop gives up (out/episode/).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
pilepick=build/release/apps/pilepick/pilepick
$pilepick render datasets/scenes/demo.yaml --out out/demo
$pilepick pile --objects 12 --seed 7 --out out/pile/scene.yaml
$pilepick render out/pile/scene.yaml --out out/pile
rm -rf out/smoke
$pilepick dataset generate --config configs/datagen/smoke.yaml --out out/smoke
$pilepick dataset stats out/smoke
rm -rf out/paste
$pilepick paste photos --views 4 --classes soda_can,cereal_box,mug,sponge --backgrounds 4 --out out/paste/in
$pilepick paste extract --photos out/paste/in/photos --out out/paste/objects
$pilepick paste generate --objects out/paste/objects --backgrounds out/paste/in/backgrounds --images 4 --per-image 6 \
  --seed 1 --out out/paste/data
$pilepick segment datasets/scenes/demo.yaml --out out/segment
$pilepick perceive datasets/scenes/demo.yaml --segmenter net --target bowl --out out/perceive
$pilepick decide --perception out/perceive --target bowl --out out/decide
$pilepick plan --perception out/perceive --target bowl --out out/plan
$pilepick view out/perceive/occupancy.ot out/plan/plan.json --out out/view/view.png --html out/view/view.html
rm -rf out/episode
$pilepick episode datasets/scenes/demo.yaml --target bowl --segmenter net --out out/episode
echo "open out/demo/overlay.png, out/pile/overlay.png, out/smoke/stats.html, out/paste/objects/review.html,"
echo "     out/paste/data/train/000000/rgb/000000.png, out/segment/overlays/0.png,"
echo "     out/perceive/overlay.png (octovis out/perceive/occupancy.ot), out/decide/decision.png"
echo "     out/plan/plan.png (out/plan/path.ply in MeshLab or Open3D), out/view/view.png"
echo "     out/view/view.html in a browser and out/episode/contact.png"
