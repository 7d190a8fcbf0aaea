#!/usr/bin/env bash
# sweep and merge through the real binary: results named after the file path (two
# files with one `name:` do not collide, nothing lands outside --results-dir), the
# sweep id check, --resume, --min-success gating, Slurm array variables as the
# shard, the CSV, the budget flags (as `run` has them; `live` and `replay` --scene
# too), and output paths checked before a run.
# Usage: test_sweep.sh STICKY SOURCE_DIR
set -euo pipefail
sticky=$1; src=$2
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_rc() { local want=$1; shift; set +e; "$@" >out.txt 2>err.txt; local rc=$?; set -e
  [ "$rc" = "$want" ] || { cat out.txt err.txt >&2; fail "exit $rc, wanted $want: $*"; }; }
mkdir -p a b
cp "$src/scenarios/cloth/translate.yaml" a/t.yaml
cp "$src/scenarios/cloth/translate.yaml" b/t.yaml   # same name: in both
sed -i 's/max: 0.1}/max: 0.07}/' b/t.yaml            # b fails on some seeds
grep -q 'max: 0.07' b/t.yaml || fail "could not tighten b/t.yaml"

# 1. Results named after the path, inside --results-dir; the default gate is "all passed".
expect_rc 2 "$sticky" sweep a/t.yaml /nonexistent.yaml --seeds 0..3 --results-dir r
expect_rc 1 "$sticky" sweep a/t.yaml b/t.yaml --seeds 0..3 --results-dir r
for s in 0 1 2 3; do [ -f r/a/t.seed$s.json ] && [ -f r/b/t.seed$s.json ] || fail "missing r/{a,b}/t.seed$s.json"; done
[ "$(find r -name '*.json' | wc -l)" = 9 ] || fail "expected 8 results and sweep.json"
grep -q "below --min-success" err.txt || fail "no min-success message"
expect_rc 0 "$sticky" sweep a/t.yaml b/t.yaml --seeds 0..3 --results-dir r --resume --min-success 0.5
[ "$(grep -c '(resumed)' out.txt)" = 8 ] || fail "--resume did not skip all 8 runs"

# A file outside the working folder: its results still land inside --results-dir.
mkdir -p sub && (cd sub && "$sticky" sweep ../a/t.yaml --seeds 0..0 --results-dir r2 >/dev/null 2>&1)
[ "$(find sub/r2 -name 't.seed0.json' | wc -l)" = 1 ] || fail "../a/t.yaml: result not inside sub/r2"
[ "$(find "$work" -name 't.seed0.json' -not -path "$work/sub/r2/*" -not -path "$work/r/*" | wc -l)" = 0 ] ||
  fail "a result landed outside --results-dir"

# 2. merge: CSV with every run, failing seeds named, gate at --min-success.
expect_rc 1 "$sticky" merge r
[ "$(wc -l < r/merged.csv)" = 9 ] || fail "merged.csv: want a header and 8 rows"
head -1 r/merged.csv | grep -q '^file,seed,pass,centroid_error,finite$' || fail "CSV header: $(head -1 r/merged.csv)"
grep -q "b/t.yaml: 4 runs, failing seeds: [0-9]" out.txt || fail "summary names no failing seeds"
grep -q "centroid_error *min .* median .* max " out.txt || fail "no min/median/max"
expect_rc 0 "$sticky" merge r --min-success 0.5
# A run's values at full precision: the CSV value equals the JSON's.
v_json=$(python3 -c "import json;print(repr(json.load(open('r/a/t.seed1.json'))['criteria'][0]['value']))")
v_csv=$(awk -F, '$1=="a/t.yaml" && $2==1 {print $4}' r/merged.csv)
python3 -c "import sys; sys.exit(float('$v_json') != float('$v_csv'))" || fail "CSV $v_csv != JSON $v_json"

# 3. Another sweep's results are refused, by sweep and by merge (unless asked).
expect_rc 2 "$sticky" sweep a/t.yaml --seeds 0..1 --results-dir r
grep -q "holds sweep" err.txt || fail "sweep into another sweep's folder not refused"
mkdir -p other && "$sticky" sweep a/t.yaml --seeds 7..7 --results-dir other >/dev/null 2>&1
cp other/a/t.seed7.json r/a/
expect_rc 2 "$sticky" merge r
grep -q "sweep_id" err.txt || fail "merge did not name the foreign result"
expect_rc 0 "$sticky" merge r --any-sweep --min-success 0.5
rm r/a/t.seed7.json
# A missing run counts as failed.
rm r/a/t.seed0.json
expect_rc 1 "$sticky" merge r --min-success 0.8
grep -q "missing: a/t.yaml seed 0" out.txt || fail "missing run not reported"

# 4. Slurm array variables pick the shard; the shards together give the whole sweep.
for task in 1 2 3 4; do
  SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=4 \
    "$sticky" sweep a/t.yaml --seeds 0..7 --results-dir s >/dev/null 2>err.txt
  grep -q "shard $((task - 1))/4, 2 of 8 runs" err.txt || fail "task $task: $(cat err.txt)"
done
expect_rc 0 "$sticky" merge s
[ "$(wc -l < s/merged.csv)" = 9 ] || fail "shards did not cover the sweep"
SLURM_ARRAY_TASK_ID=9 SLURM_ARRAY_TASK_COUNT=4 expect_rc 2 "$sticky" sweep a/t.yaml --seeds 0..7 --results-dir s

# 4b. sweep takes run's budget flags: a file over a budget is refused before any run
# (exit 2, the flag named), and the flag lets the user who means it through.
expect_rc 2 "$sticky" sweep a/t.yaml --seeds 0..1 --results-dir bud --max-time-limit 1
grep -q "time_limit: more than the budget of .*(--max-time-limit)" err.txt || fail "budget message: $(cat err.txt)"
[ "$(find bud -name '*.seed*.json' 2>/dev/null | wc -l)" = 0 ] || fail "a run started before the budget refused the file"
expect_rc 2 "$sticky" run a/t.yaml --max-time-limit 1   # the same refusal as run's
{ cat a/t.yaml; for i in $(seq 1 14000); do printf '# padding line %04d to pass the 1024 KB file budget........................\n' "$i"; done; } > big.yaml
[ "$(stat -c %s big.yaml)" -gt 1048576 ] || fail "big.yaml is not over the default file budget"
expect_rc 2 "$sticky" sweep big.yaml --seeds 0..0 --results-dir big
grep -q "(--max-file-kb)" err.txt || fail "file budget message: $(cat err.txt)"
expect_rc 0 "$sticky" sweep big.yaml --seeds 0..0 --results-dir big --max-file-kb 2048
[ -f big/big.seed0.json ] || fail "--max-file-kb did not let the sweep run big.yaml"

# 5. Bad values and output paths fail before the run, with exit 2.
expect_rc 2 "$sticky" run a/t.yaml --size 640x360junk
expect_rc 2 "$sticky" run a/t.yaml --results /missing/x.json
grep -q "does not exist" err.txt || fail "no reason for the bad output path"
[ ! -s out.txt ] || fail "the run started before the output path was checked"
expect_rc 2 "$sticky" sweep a/t.yaml --seeds 3..1
expect_rc 2 "$sticky" sweep a/t.yaml --seeds 0..1 --shard 4/4
expect_rc 0 "$sticky" run a/t.yaml --results -
python3 -c "import json,sys; json.loads(open('out.txt').read())" || fail "--results - is not JSON on stdout"
# 6. A trace: a header line naming the columns, then lines starting with "t".
expect_rc 0 "$sticky" run a/t.yaml --trace tr.jsonl
head -1 tr.jsonl | grep -q '^{"header":"sticky trace","app":"cloth",.*"measures":\["centroid_error","finite","fingers"\]' ||
  fail "trace header: $(head -1 tr.jsonl)"
[ "$(tail -n +2 tr.jsonl | grep -vc '^{"t":')" = 0 ] || fail "a trace line does not start with t"
# 7. Progress without a terminal: run reports simulated time in 10% steps, sweep runs done with an ETA.
expect_rc 0 "$sticky" run a/t.yaml
[ "$(grep -c 'simulated (.*%), .* elapsed, ETA' err.txt)" -ge 5 ] || fail "run progress: $(cat err.txt)"
grep -q '100%' err.txt || fail "run progress never reached 100%"
expect_rc 0 "$sticky" sweep a/t.yaml --seeds 0..9 --results-dir p
[ "$(grep -c 'runs done (.* passed, 0 resumed), .* elapsed, ETA' err.txt)" = 10 ] || fail "sweep progress: $(cat err.txt)"
# 8. live and replay --scene check the scene file against the same budgets, with the same flags.
rec=$src/scenarios/recordings/demo_pinch.osc
expect_rc 2 "$sticky" replay "$rec" --app cloth --scene big.yaml -q
grep -q "(--max-file-kb)" err.txt || fail "replay --scene: file budget message: $(cat err.txt)"
expect_rc 2 "$sticky" live --app cloth --scene big.yaml --duration 0.1
grep -q "(--max-file-kb)" err.txt || fail "live --scene: file budget message: $(cat err.txt)"
expect_rc 0 "$sticky" replay "$rec" --app cloth --scene big.yaml -q --max-file-kb 2048
echo "test_sweep: all checks passed"
