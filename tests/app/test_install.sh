#!/usr/bin/env bash
# A relocatable install: `cmake --install` puts the binary in bin/ and the models
# and scenarios in share/sticky; moved elsewhere, the binary runs a teleop scenario
# from its own share/sticky, not from the source tree; STICKY_DATA and --data-dir
# point elsewhere. Usage: test_install.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cmake --install "$build" --prefix "$work/p" > "$work/install.log" || fail "install: $(cat "$work/install.log")"
mv "$work/p" "$work/moved"   # relocated after installing
bin=$work/moved/bin/sticky
share=$work/moved/share/sticky
[ -f "$share/models/table.xml" ] && [ -f "$share/scenarios/teleop/slide_floppy_disk.yaml" ] || fail "data not installed"
mkdir "$work/cwd" && cd "$work/cwd"
scenario=$share/scenarios/teleop/slide_floppy_disk.yaml

# The models come from the install: without its table piece the scene cannot be composed.
mv "$share/models/table.xml" "$share/models/table.xml.off"
set +e; "$bin" run "$scenario" > out.txt 2> err.txt; rc=$?; set -e
[ $rc = 2 ] && grep -q "$share/models/table.xml" err.txt || fail "not the install's models (exit $rc): $(cat err.txt)"
mv "$share/models/table.xml.off" "$share/models/table.xml"
# STICKY_DATA and --data-dir take precedence (here: a copy missing the same piece).
cp -r "$share" "$work/alt" && rm "$work/alt/models/table.xml"
set +e; STICKY_DATA=$work/alt "$bin" run "$scenario" > out.txt 2> err.txt; rc=$?; set -e
[ $rc = 2 ] && grep -q "$work/alt/models/table.xml" err.txt || fail "STICKY_DATA ignored: $(cat err.txt)"
set +e; "$bin" --data-dir "$work/alt" run "$scenario" > out.txt 2> err.txt; rc=$?; set -e
[ $rc = 2 ] && grep -q "$work/alt/models/table.xml" err.txt || fail "--data-dir ignored: $(cat err.txt)"
# Complete, it runs the task from anywhere.
"$bin" run "$scenario" --results r.json > out.txt 2> err.txt || fail "installed run failed: $(cat out.txt err.txt)"
grep -q '^PASS' out.txt || fail "no verdict: $(cat out.txt)"
echo "test_install: the moved install runs on its own data"
