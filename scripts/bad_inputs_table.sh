#!/usr/bin/env bash
# Rewrites the table of bad inputs in docs/reliability.md from what the built tool prints today: runs the rows of
# tests/test_bad_inputs_cli.cpp against BUILD_DIR's tool (default build) and, when every row passes, puts the
# table between the markers of the document. The test fails while the committed table differs from its output.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
doc=docs/reliability.md
table=$(mktemp)
trap 'rm -f "$table"' EXIT
if ! BURSTAR_BAD_INPUTS_TABLE=$table "$build_dir/tests/test_bad_inputs_cli" >"$table.log" 2>&1; then
  cat "$table.log" >&2
  echo "bad_inputs_table: a row failed; $doc left as it was" >&2
  rm -f "$table.log"
  exit 1
fi
rm -f "$table.log"
python3 - "$doc" "$table" <<'PY'
import sys
doc_path, table_path = sys.argv[1], sys.argv[2]
begin = "<!-- bad-inputs-table:begin"
end = "<!-- bad-inputs-table:end -->"
doc = open(doc_path).read()
table = open(table_path).read()
start = doc.index(begin)
first = doc.index("\n", start) + 1
stop = doc.index(end)
open(doc_path, "w").write(doc[:first] + table + doc[stop:])
PY
echo "bad_inputs_table: $doc updated ($(grep -c '^| [0-9]' "$table") rows)"
