#!/usr/bin/env bash
# Runs one libFuzzer target for a while: tools/fuzz.sh TARGET SECONDS
# TARGET: scene, catalog, mesh, configs, pcd, coco, png, octree, bop, perception, weights,
# judge, plan (tests/fuzz/corpus/ lists them). Builds the `fuzz` preset
# (clang, ASan + UBSan) the first time; starts from tests/fuzz/corpus/TARGET and keeps what
# it finds in build/fuzz/corpus/TARGET; a crash is written to build/fuzz/crashes/TARGET/.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: tools/fuzz.sh TARGET SECONDS}
seconds=${2:?usage: tools/fuzz.sh TARGET SECONDS}
[ -d tests/fuzz/corpus/"$target" ] || { echo "fuzz.sh: no target '$target' (tests/fuzz/corpus/ lists them)" >&2; exit 2; }
[ -f build/fuzz/build.ninja ] || cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "fuzz_$target"
work=build/fuzz/corpus/$target crashes=build/fuzz/crashes/$target
mkdir -p "$work" "$crashes"
# UBSan findings stop the run like crashes; leaks of the libraries' own static state do not.
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=detect_leaks=0
exec "build/fuzz/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$crashes/" -print_final_stats=1 "$work" tests/fuzz/corpus/"$target"
