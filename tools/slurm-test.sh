#!/usr/bin/env bash
# slurm-test.sh: the cluster path tested end to end on a one-node Slurm cluster started
# here (tools/slurm-cluster.sh; needs root). Needs the local smoke run (make test makes it).
#  1. a member cancelled mid-run (scancel) leaves no finished-looking file, resumes from its
#     checkpoint when run again, and ends bit for bit equal to an uninterrupted member; one
#     killed outright (SIGKILL, as on a failed node) fails and leaves no finished-looking file;
#  2. a member over its time limit (srun --time) is reported by make as failed, its outputs
#     absent;
#  3. the smoke pipeline with each member placed by srun equals the local smoke run
#     (tools/rerun-and-compare.sh).
# Prints each check's verdict and time; exit 0 when all hold.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build/smoke ] || { echo "slurm-test: run make test (the local smoke run) first" >&2; exit 2; }
cluster=/tmp/gr-slurm-test
t0=$(date +%s)
tools/slurm-cluster.sh start "$cluster"
trap 'tools/slurm-cluster.sh stop "$cluster"' EXIT
. "$cluster/env"
echo "slurm-test: cluster up in $(( $(date +%s) - t0 )) s"
work=build/slurm-test
rm -rf "$work" && mkdir -p "$work"
failures=0
check() { if eval "$2"; then echo "slurm-test: ok   $1"; else echo "slurm-test: FAIL $1"; failures=$((failures + 1)); fi; }

# 2, started first: it holds one CPU until the limit bites (a minute or more)
limit_member=$work/limit/runs/incline_A19.5/seed1.manifest.json
( rc=0
  make PROFILE=smoke B="$work/limit" LAUNCH='srun -n1 -c1 --time=1 --quiet' \
    INCLINE_MEMBER_SET='--set run.steps=100000000 --set run.sample_start_time=1' "$limit_member" \
    > "$work/limit.log" 2>&1 || rc=$?
  echo "$rc" > "$work/limit.rc" ) &
limit_pid=$!

# 1
member=(build/bin/simulate --config data/smoke/bin.json --seed 7 --steps 300000 --checkpoint-interval 50000 --quiet)
s=$(date +%s)
"${member[@]}" --out "$work/whole.h5"
srun -n1 -c1 --job-name=gr-cut --quiet "${member[@]}" --out "$work/cut.h5" 2> "$work/cut.log" &
cut_pid=$!
for _ in $(seq 600); do [ -s "$work/cut.h5.checkpoint.h5" ] && break; sleep 0.1; done
sleep 1
scancel --name=gr-cut
wait "$cut_pid" || true
check "a cancelled member left a checkpoint" "[ -s $work/cut.h5.checkpoint.h5 ]"
check "a cancelled member left no finished-looking file" "[ ! -e $work/cut.h5 ] && [ ! -e $work/cut.manifest.json ]"
srun -n1 -c1 --quiet "${member[@]}" --out "$work/cut.h5" 2> "$work/resume.log"
check "the member resumed from its checkpoint" "grep -q 'resuming from' $work/resume.log"
check "the resumed member equals the uninterrupted one bit for bit" "h5diff -q $work/whole.h5 $work/cut.h5"
echo "slurm-test: cancel and resume in $(( $(date +%s) - s )) s"

# 1b: a member whose process dies at once, as on a node that fails (SIGKILL: no handler runs)
srun -n1 -c1 --job-name=gr-lost --quiet "${member[@]}" --out "$work/lost.h5" 2> "$work/lost.log" &
lost_pid=$!
for _ in $(seq 600); do [ -s "$work/lost.h5.checkpoint.h5" ] && break; sleep 0.1; done
# the task itself (its command line starts with the program), not srun, whose arguments are the same
pkill -9 -f -- "^${member[0]} .*--out $work/lost.h5" || true
lost_rc=0
wait "$lost_pid" || lost_rc=$?
check "srun reports a member killed by SIGKILL as failed" "[ $lost_rc -ne 0 ]"
check "the killed member's process is gone" "! pgrep -f -- '^${member[0]} .*--out $work/lost.h5' > /dev/null"
check "a killed member left no finished-looking file" "[ ! -e $work/lost.h5 ] && [ ! -e $work/lost.manifest.json ]"

s=$(date +%s)
wait "$limit_pid" || true
check "make reports the member over its time limit as failed" \
  "[ -s $work/limit.rc ] && [ \"\$(cat $work/limit.rc)\" != 0 ] && grep -q 'TIME LIMIT' $work/limit.log && grep -q 'Error' $work/limit.log"
check "the member over its time limit left no outputs" "[ ! -e $limit_member ] && [ ! -e ${limit_member%.manifest.json}.h5 ]"
echo "slurm-test: time limit waited $(( $(date +%s) - s )) s more"

# 3
s=$(date +%s)
check "the smoke pipeline through srun equals the local run" \
  "tools/rerun-and-compare.sh smoke slurm SLURM_CONF=$SLURM_CONF -- LAUNCH='srun -n1 -c1 --quiet' -j4"
echo "slurm-test: smoke through srun and its comparison in $(( $(date +%s) - s )) s"
echo "slurm-test: $failures failed, $(( $(date +%s) - t0 )) s in all"
[ "$failures" -eq 0 ]
