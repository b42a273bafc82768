#!/usr/bin/env bash
# Refetches third_party/chartjs/chart.umd.min.js: Chart.js's UMD build, which defines
# the global Chart, for the self-contained report.html that `pilepick bench` writes.
# The file is taken from the npm package as published (it is already minified); only its
# last line, a sourceMappingURL comment naming a map the page does not carry, is dropped.
# The version and the tarball's integrity are pinned, so the same bytes come out every
# time; to move to another version, change both (npm view chart.js@X dist.integrity).
set -euo pipefail
cd "$(dirname "$0")/.."

CHARTJS_VERSION=4.6.3
CHARTJS_INTEGRITY=sha512-KbF9XJ3USE/eqhh5yNJh5fNIu/yDtVabYaNk2SueG86wpmN4XPAp+EAiOsTMQWdvnhUEDfvqd3RJuM37cWEKXg==

out=third_party/chartjs
page=modules/loop/src/bench_report.html
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

(
  cd "$tmp"
  npm pack --silent "chart.js@$CHARTJS_VERSION" >/dev/null
  tgz="chart.js-$CHARTJS_VERSION.tgz"
  integrity=$(node -e 'const f = require("fs").readFileSync(process.argv[1]);
    process.stdout.write("sha512-" + require("crypto").createHash("sha512").update(f).digest("base64"));' "$tgz")
  if [ "$integrity" != "$CHARTJS_INTEGRITY" ]; then
    echo "vendor-chartjs: $tgz has integrity $integrity, expected $CHARTJS_INTEGRITY" >&2
    exit 1
  fi
  tar -xzf "$tgz"
)

src="$tmp/package/dist/chart.umd.min.js"
if [ ! -f "$src" ]; then
  echo "vendor-chartjs: chart.js@$CHARTJS_VERSION ships no dist/chart.umd.min.js" >&2
  exit 1
fi
if ! head -c 200 "$src" | grep -qF "Chart.js v$CHARTJS_VERSION"; then
  echo "vendor-chartjs: $src does not say it is Chart.js v$CHARTJS_VERSION" >&2
  exit 1
fi
# The map is not vendored, and inline in the page the comment would point at a file
# beside report.html; the browser's developer tools would try to load it.
sed '/^\/\/# sourceMappingURL=/d' "$src" > "$tmp/chart.umd.min.js"
if grep -q 'sourceMappingURL' "$tmp/chart.umd.min.js"; then
  echo "vendor-chartjs: a sourceMappingURL is left in the file" >&2
  exit 1
fi

# The file is pasted into a C++ raw string literal and into an inline <script>: any of
# the first three would end one of them early, and the last would be taken for a
# placeholder of the page template.
for bad in ')pilepick_js"' '</script' '<!--' '/*@'; do
  if grep -qiF -- "$bad" "$tmp/chart.umd.min.js"; then
    echo "vendor-chartjs: chart.umd.min.js contains '$bad'; it cannot be embedded" >&2
    exit 1
  fi
done

if [ -f "$page" ] && grep -qF ')pilepick_js"' "$page"; then
  echo "vendor-chartjs: $page contains ')pilepick_js\"'; it cannot be embedded" >&2
  exit 1
fi

mkdir -p "$out"
cp "$tmp/chart.umd.min.js" "$out/chart.umd.min.js"
cp "$tmp/package/LICENSE.md" "$out/LICENSE"
echo "vendor-chartjs: $out/chart.umd.min.js $(wc -c < "$out/chart.umd.min.js") bytes," \
  "sha256 $(sha256sum "$out/chart.umd.min.js" | cut -d' ' -f1)"
