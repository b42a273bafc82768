#!/usr/bin/env bash
# Rebuilds third_party/three/three.min.js: three.js plus OrbitControls as one
# minified IIFE that defines the global THREE, for the self-contained page of
# `pilepick view --html`. Only the names listed below are exported, so esbuild
# drops the rest of three.js; add a name here when the page starts using it.
# Versions are pinned so the same bundle comes out every time.
set -euo pipefail
cd "$(dirname "$0")/.."

THREE_VERSION=0.187.0
ESBUILD_VERSION=0.28.2
# What modules/viz/src/view_page.html uses from THREE.
names=(
  WebGLRenderer Scene PerspectiveCamera Color SRGBColorSpace
  AmbientLight DirectionalLight
  BoxGeometry CylinderGeometry SphereGeometry EdgesGeometry
  InstancedMesh InstancedBufferAttribute MeshLambertMaterial
  LineSegments LineBasicMaterial
  Matrix4 Vector3 Quaternion Raycaster
)

out=third_party/three
page=modules/viz/src/view_page.html
# Every THREE.X the page uses must be exported, or the page fails when it runs.
for used in $(grep -o 'THREE\.[A-Za-z0-9_]*' "$page" | cut -d. -f2 | sort -u); do
  if [ "$used" != OrbitControls ] && [[ " ${names[*]} " != *" $used "* ]]; then
    echo "vendor-three: $page uses THREE.$used; add it to names" >&2
    exit 1
  fi
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

(
  cd "$tmp"
  npm init -y >/dev/null
  # esbuild's install script only checks its binary, which comes in a platform package.
  npm install --no-audit --no-fund --save-exact --ignore-scripts \
    "three@$THREE_VERSION" "esbuild@$ESBUILD_VERSION" >/dev/null
  {
    echo "export { $(IFS=,; echo "${names[*]}" | sed 's/,/, /g') } from 'three';"
    echo "export { OrbitControls } from 'three/addons/controls/OrbitControls.js';"
  } > entry.js
  npx --no-install esbuild entry.js --bundle --minify --format=iife --global-name=THREE \
    --legal-comments=none --log-level=warning --outfile=three.min.js
)

# The bundle is pasted into a C++ raw string literal and into an inline
# <script>: any of the first three would end one of them early, and the last
# would be taken for a placeholder of the page template.
for bad in ')pilepick_js"' '</script' '<!--' '/*@'; do
  if grep -qiF -- "$bad" "$tmp/three.min.js"; then
    echo "vendor-three: bundle contains '$bad'; it cannot be embedded" >&2
    exit 1
  fi
done

if grep -qF ')pilepick_js"' "$page"; then
  echo "vendor-three: $page contains ')pilepick_js\"'; it cannot be embedded" >&2
  exit 1
fi

mkdir -p "$out"
cp "$tmp/three.min.js" "$out/three.min.js"
cp "$tmp/node_modules/three/LICENSE" "$out/LICENSE"
echo "vendor-three: $out/three.min.js $(wc -c < "$out/three.min.js") bytes," \
  "sha256 $(sha256sum "$out/three.min.js" | cut -d' ' -f1)"
