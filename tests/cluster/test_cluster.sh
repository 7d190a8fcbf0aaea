#!/usr/bin/env bash
# The same sweep three ways gives the same merged table: a 4-task Slurm job array
# on a real single-node cluster (munged, slurmctld, slurmd started here, stopped at
# the end), GNU parallel with 2 jobs, and one local `sticky sweep`.
# Usage: test_cluster.sh STICKY SOURCE_DIR. Exit 77 (skipped) without root or Slurm.
set -euo pipefail
sticky=$1; src=$2
work=$(mktemp -d)
cluster=$work/cluster
cleanup() { "$src/tools/slurm/local_cluster" stop "$cluster" || true; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$work"
mkdir -p scenarios
# Two cheap cloth scenarios whose outcome depends on the seed.
cp "$src/scenarios/cloth/translate.yaml" "$src/scenarios/cloth/rotate.yaml" scenarios/
files=(scenarios/translate.yaml scenarios/rotate.yaml)
seeds=0..3

# Local reference.
"$sticky" sweep "${files[@]}" --seeds $seeds --results-dir local >/dev/null 2>&1
"$sticky" merge local >/dev/null 2>&1

# Slurm: 4 array tasks, each its shard. Ports from the build's path, so two checkouts
# testing at once on one machine do not share a slurmctld.
export STICKY_SLURM_PORT=$((17000 + 2 * ($(printf '%s' "$sticky" | cksum | cut -d' ' -f1) % 1000)))
set +e; "$src/tools/slurm/local_cluster" start "$cluster" > env.sh; rc=$?; set -e
[ $rc = 77 ] && exit 77
[ $rc = 0 ] || fail "the local cluster did not start"
# shellcheck disable=SC1091
source env.sh
STICKY=$sticky sbatch --wait --quiet --array=0-3 -o "slurm-%a.log" \
  "$src/tools/slurm/sweep.sbatch" $seeds slurm "${files[@]}" || fail "the array job failed: $(cat slurm-*.log)"
for a in 0 1 2 3; do grep -q "shard $a/4, 2 of 8 runs" "slurm-$a.log" || fail "task $a: $(cat "slurm-$a.log")"; done
"$sticky" merge slurm > slurm-merge.txt 2>&1 || fail "merge of the Slurm sweep: $(cat slurm-merge.txt)"

# GNU parallel: two jobs, one shard each.
parallel --will-cite -j 2 "$sticky" sweep "${files[@]}" --seeds $seeds --results-dir gnu --shard {}/2 \
  ::: 0 1 > parallel.txt 2>&1 || fail "parallel: $(cat parallel.txt)"
"$sticky" merge gnu > gnu-merge.txt 2>&1 || fail "merge of the parallel sweep: $(cat gnu-merge.txt)"

# Same runs, same values, same sweep id.
[ "$(wc -l < local/merged.csv)" = 9 ] || fail "local: want 8 runs"
cmp local/merged.csv slurm/merged.csv || fail "Slurm table differs: $(diff local/merged.csv slurm/merged.csv)"
cmp local/merged.csv gnu/merged.csv || fail "parallel table differs: $(diff local/merged.csv gnu/merged.csv)"
id=$(python3 -c "import json;print(json.load(open('local/sweep.json'))['sweep_id'])")
grep -q "sweep $id" slurm-merge.txt && grep -q "sweep $id" gnu-merge.txt || fail "sweep ids differ"
echo "test_cluster: Slurm (4 tasks), GNU parallel (2 jobs) and a local sweep agree on 8 runs"
