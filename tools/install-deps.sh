#!/usr/bin/env bash
# Installs every Debian package pilepick needs; with --tests also what only the tests
# use (a headless browser that opens the 3D page `pilepick view` writes, Open MPI's
# launcher that shards a bench). Non-interactive
# and idempotent: packages already present are skipped, so a second run costs a few
# dpkg queries.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev
  libembree-dev libbullet-dev libopencv-dev
  libpcl-dev liboctomap-dev libompl-dev libfcl-dev libtorch-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)
if [ "${1:-}" = "--tests" ]; then
  packages+=(chromium openmpi-bin)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
