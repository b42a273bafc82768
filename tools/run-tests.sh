#!/usr/bin/env bash
# Every test: installs what is missing, builds Release with tests, runs CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh --tests
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
ctest --preset release -j "$(nproc)"
