#!/usr/bin/env bash
# Every test: installs what is missing, builds Release with tests, runs CTest; then the
# sanitizer suite: the test programs the `asan` preset names (PILEPICK_TEST_SUITES; the long
# training, evaluation and CLI suites run in the Release pass only) built with ASan and
# UBSan, where any leak or undefined behaviour fails the test.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh --tests
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
ctest --preset release -j "$(nproc)"
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$(nproc)"
ctest --preset asan -j "$(nproc)"
