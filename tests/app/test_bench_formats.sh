#!/usr/bin/env bash
# Bench output formats through the real binary (the quick cloth suite): --json is
# one JSON document (an array), --jsonl one row a line, both with the settings as
# fields ("params") and the build; CSV numbers read back to the JSON's doubles;
# "-" writes rows to stdout with the table on stderr. Usage: test_bench_formats.sh STICKY
set -euo pipefail
sticky=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
"$sticky" bench cloth --quick --json rows.json --jsonl rows.jsonl --csv rows.csv > table.txt 2> err.txt
"$sticky" bench cloth --quick --json - > stdout.json 2> stderr.txt
python3 - <<'PY'
import csv, json, sys
def fail(msg):
    sys.exit("FAIL: " + msg)
rows = json.load(open("rows.json"))
if not isinstance(rows, list) or not rows:
    fail("--json is not a non-empty array")
lines = [json.loads(l) for l in open("rows.jsonl")]
if len(lines) != len(rows):
    fail("--jsonl has %d rows, --json %d" % (len(lines), len(rows)))
for r in rows:
    for k in ("suite", "case", "impl", "time_us", "error", "settings", "params", "sticky_version", "sticky_commit"):
        if k not in r:
            fail("row without " + k)
    words = dict(w.split("=", 1) for w in r["settings"].split() if "=" in w)
    if set(words) != set(r["params"]):
        fail("params %s do not match settings %s" % (r["params"], r["settings"]))
    if isinstance(r["params"].get("substeps"), float):
        fail("an integer setting became a float")
csv_rows = list(csv.DictReader(open("rows.csv")))
if len(csv_rows) != len(rows):
    fail("CSV row count")
for c, j in zip(csv_rows, lines):
    if float(c["time_us"]) != j["time_us"] or float(c["error"]) != j["error"]:
        fail("CSV lost precision: %s vs %s" % (c["time_us"], j["time_us"]))
if not isinstance(json.load(open("stdout.json")), list):
    fail("--json - did not write the array to stdout")
if "suite" not in open("stderr.txt").read():
    fail("the table did not go to stderr")
PY
# --only: words known before a run choose cloth-stability's settings; a word known only
# after it (stable=yes) still keeps the rows that carry it, instead of none; a word
# that is not key=value is refused (exit 2); a filter that keeps nothing says so.
"$sticky" bench cloth-stability --quick --only size=16,substeps=4,stable=yes --jsonl only.jsonl > /dev/null 2>&1
python3 - <<'PY'
import json, sys
rows = [json.loads(l) for l in open("only.jsonl")]
if not rows:
    sys.exit("FAIL: --only with a word known after the run kept no row")
for r in rows:
    w = r["settings"].split()
    if r["size"] != 16 or "substeps=4" not in w or "stable=yes" not in w:
        sys.exit("FAIL: --only kept a row without its words: %s" % r["settings"])
PY
set +e
"$sticky" bench cloth-stability --quick --only size=16,bogus > /dev/null 2> bad.txt
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "FAIL: --only bogus exited $rc, not 2"; exit 1; }
grep -q "not a key=value word" bad.txt || { echo "FAIL: --only bogus gave no reason"; cat bad.txt; exit 1; }
"$sticky" bench cloth-stability --quick --only size=999 > /dev/null 2> none.txt
grep -q "no row carries every word of --only" none.txt || { echo "FAIL: an empty --only result was silent"; exit 1; }
echo "test_bench_formats: JSON array, JSON lines and full-precision CSV agree; --only keeps, refuses and reports"
