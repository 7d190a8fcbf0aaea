#!/usr/bin/env bash
# A recording sticky wrote, sent by liblo's own `oscsendfile` into `sticky live`,
# gives the frames `sticky replay` reads from the file: same touches in the same
# order, the final all-up frame included (oscsendfile used to fail on /sticky/end
# and drop the bundle before it). Also: a recording that sticky live itself writes
# from that traffic is sendable again. Usage: test_oscsendfile.sh STICKY SOURCE_DIR PORT
set -euo pipefail
sticky=$1; src=$2; port=$3
command -v oscsendfile >/dev/null || { echo "oscsendfile missing (liblo-tools)" >&2; exit 1; }
work=$(mktemp -d); live_pid=""
trap '[ -n "$live_pid" ] && kill "$live_pid" 2>/dev/null; rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
rec=$src/scenarios/recordings/demo_pinch.osc

# Touch content of a frames file, one line per frame, times left out (live adds
# network and scheduling delay; the order and the touches must match exactly).
touches() { python3 -c '
import json, sys
for line in open(sys.argv[1]):
    f = json.loads(line)
    print([(t["id"], t["source"], round(t["u"], 6), round(t["v"], 6)) for t in f["touches"]])' "$1"; }

send_into_live() {  # RECORDING OUT_PREFIX
  "$sticky" live --app monitor --quiet --port "$port" --duration 8 --frames "$2.frames.jsonl" \
    --record "$2.rec.osc" 2> "$2.stderr" &
  live_pid=$!
  for _ in $(seq 100); do grep -q listening "$2.stderr" && break; sleep 0.1; done
  grep -q listening "$2.stderr" || fail "sticky live did not start: $(cat "$2.stderr")"
  oscsendfile localhost "$port" "$1" > "$2.send.txt" 2>&1 || fail "oscsendfile failed: $(cat "$2.send.txt")"
  [ ! -s "$2.send.txt" ] || fail "oscsendfile complained: $(cat "$2.send.txt")"
  wait "$live_pid" || fail "sticky live: $(cat "$2.stderr")"
  live_pid=""
}

"$sticky" replay "$rec" --app monitor --quiet --frames "$work/replay.jsonl" 2>/dev/null
touches "$work/replay.jsonl" > "$work/replay.txt"
[ "$(tail -1 "$work/replay.txt")" = "[]" ] || fail "the replay does not end with all touches up"

send_into_live "$rec" "$work/a"
touches "$work/a.frames.jsonl" > "$work/a.txt"
diff "$work/replay.txt" "$work/a.txt" > "$work/diff.txt" || fail "live frames differ from the replay: $(head -20 "$work/diff.txt")"

# What live recorded from oscsendfile's traffic is itself sendable, with the same frames.
send_into_live "$work/a.rec.osc" "$work/b"
touches "$work/b.frames.jsonl" > "$work/b.txt"
diff "$work/replay.txt" "$work/b.txt" > "$work/diff.txt" || fail "second generation differs: $(head -20 "$work/diff.txt")"
echo "test_oscsendfile: $(wc -l < "$work/replay.txt") frames identical through oscsendfile, twice"
