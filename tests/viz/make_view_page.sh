#!/usr/bin/env bash
# Fills the view page template by hand, the way `pilepick view --html` does, to try
# the page in a browser: make_view_page.sh TEMPLATE THREE DATA OUT
# e.g. tests/viz/make_view_page.sh modules/viz/src/view_page.html \
#        third_party/three/three.min.js tests/viz/view_page_sample.json /tmp/view.html
set -euo pipefail
if [ $# -ne 4 ]; then
  echo "usage: $0 TEMPLATE THREE DATA OUT" >&2
  exit 2
fi
node - "$@" <<'JS'
const fs = require('fs');
const [template, three, data, out] = process.argv.slice(2).map((f, i) => i < 3 ? fs.readFileSync(f, 'utf8') : f);
JSON.parse(data);  // fail here rather than in the browser
// Inside <script> a "</script" in a string would end the script: JSON has "<" only in
// strings, where \u003c means the same.
const json = data.trim().replace(/</g, '\\u003c');
const fill = (text, mark, value) => {
  const parts = text.split(mark);
  if (parts.length !== 2) throw new Error(`template must hold ${mark} exactly once`);
  return parts[0] + value + parts[1];
};
fs.writeFileSync(out, fill(fill(template, '/*@THREE@*/', three), '/*@DATA@*/', json));
JS
