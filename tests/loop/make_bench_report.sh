#!/usr/bin/env bash
# Fills the bench report template by hand, the way `pilepick bench` does for its
# report.html, to try the page in a browser: make_bench_report.sh TEMPLATE CHART DATA OUT
# e.g. tests/loop/make_bench_report.sh modules/loop/src/bench_report.html \
#        third_party/chartjs/chart.umd.min.js tests/loop/bench_report_sample.json /tmp/report.html
set -euo pipefail
if [ $# -ne 4 ]; then
  echo "usage: $0 TEMPLATE CHART DATA OUT" >&2
  exit 2
fi
node - "$@" <<'JS'
const fs = require('fs');
const [template, chart, data, out] = process.argv.slice(2).map((f, i) => i < 3 ? fs.readFileSync(f, 'utf8') : f);
JSON.parse(data);  // fail here rather than in the browser
// Inside <script> a "</script" in a string would end the script: JSON has "<" only in
// strings, where \u003c means the same.
const json = data.trim().replace(/</g, '\\u003c');
const at = mark => {
  const parts = template.split(mark);
  if (parts.length !== 2) throw new Error(`template must hold ${mark} exactly once`);
  return parts[0].length;
};
// Chart.js comes first, so that a placeholder's text inside the data is never taken
// for the placeholder itself, whichever is filled first.
if (at('/*@CHART@*/') > at('/*@DATA@*/')) throw new Error('template must hold /*@CHART@*/ before /*@DATA@*/');
// Functions as replacements: Chart.js holds "$&" and the like, which a string replacement would expand.
fs.writeFileSync(out, template.replace('/*@DATA@*/', () => json).replace('/*@CHART@*/', () => chart));
JS
