#!/usr/bin/env bash
# Fills a page template by hand, the way pilepick does when it writes view.html or
# report.html, to try the page in a browser:
#   tools/fill-page.sh TEMPLATE OUT MARK=FILE...
# e.g. tools/fill-page.sh modules/viz/src/view_page.html /tmp/view.html \
#        '/*@THREE@*/=third_party/three/three.min.js' '/*@DATA@*/=tests/viz/view_page_sample.json'
#      tools/fill-page.sh modules/loop/src/bench_report.html /tmp/report.html \
#        '/*@CHART@*/=third_party/chartjs/chart.umd.min.js' '/*@DATA@*/=tests/loop/bench_report_sample.json'
# A .json file is checked and has every "<" written \u003c, as pilepick writes its data.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 TEMPLATE OUT MARK=FILE..." >&2
  exit 2
fi
node - "$@" <<'JS'
const fs = require('fs');
const [template_file, out, ...pairs] = process.argv.slice(2);
let page = fs.readFileSync(template_file, 'utf8');
// Every mark is found in the template before any is filled, so that text a file brings in
// is never taken for a mark.
const fills = pairs.map(pair => {
  const eq = pair.indexOf('=');
  const mark = pair.slice(0, eq), file = pair.slice(eq + 1);
  let text = fs.readFileSync(file, 'utf8');
  if (file.endsWith('.json')) {
    JSON.parse(text);  // fail here rather than in the browser
    // Inside <script> a "</script" in a string would end the script: JSON has "<" only in
    // strings, where \u003c means the same.
    text = text.trim().replace(/</g, '\\u003c');
  }
  const at = page.indexOf(mark);
  if (at < 0 || page.indexOf(mark, at + 1) >= 0) throw new Error(`${template_file} must hold ${mark} exactly once`);
  return {at, mark, text};
});
fills.sort((a, b) => b.at - a.at);  // from the end, so that earlier positions stay valid
for (const f of fills) page = page.slice(0, f.at) + f.text + page.slice(f.at + f.mark.length);
fs.writeFileSync(out, page);
JS
