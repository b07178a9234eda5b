#!/usr/bin/env bash
# Side-by-side: our engine and LAMMPS (pair_style gran/hooke) on the same steady state, the
# same dt and number of steps, 1 thread each; prints the ratio. SYSTEM bin: the closed-base
# bin (LAMMPS cannot cut a slot outlet into fix wall/gran, so both run with a closed flat
# base); incline: the 22.5 deg layer over its bumpy base (held atoms in LAMMPS), counted
# in flowing particles for both.
# The two codes run in turn, ROUNDS times. On a shared machine the host's load comes and
# goes: each round's ratio pairs two runs a minute apart, and the median of those is the
# figure; the best of each code is printed too (a fast round of one code alone skews it).
# Installs Debian's lammps package here only, if lmp / lmp_serial is missing; if LAMMPS
# cannot be installed or run, says so and exits 0 after printing our own figure.
# usage: bench/lammps_compare.sh [BUILD_DIR] [STEPS] [ROUNDS] [SYSTEM]
set -euo pipefail
build=${1:-build}
steps=${2:-2000}
rounds=${3:-3}
system=${4:-bin}
case "$system" in bin) closed=--closed-base ;; incline) closed= ;; *) echo "SYSTEM = $system must be bin or incline" >&2; exit 2 ;; esac
work="$build/bench/lammps"
mkdir -p "$work"
export OMP_NUM_THREADS=1

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/bench/lammps-input" --out-dir "$work" --steps "$steps" --system "$system" --cache "$build/bench" >/dev/null
# the flowing particles (atom type 1 of the data file): LAMMPS' atom count includes a held base
flowing=$(awk '/^Atoms/ {on = 1; next} /^Velocities/ {on = 0} on && NF >= 7 && $2 == 1 {n++} END {print n}' "$work/$system.data")

# our engine's own time (engine-bench leaves the coarse-graining out of it: LAMMPS does none)
run_ours() {
  "$build/bench/engine-bench" --system "$system" $closed --steps "$steps" --threads 1 --cache "$build/bench" |
    awk '/^threads 1/ {print $6; exit}'
}

lmp=$(command -v lmp || command -v lmp_serial || true)
if [ -z "$lmp" ]; then
  echo "lammps: not installed; trying apt-get install -y lammps"
  (apt-get install -y lammps >"$work/apt.log" 2>&1 || { apt-get update >>"$work/apt.log" 2>&1 &&
    apt-get install -y lammps >>"$work/apt.log" 2>&1; }) || true
  lmp=$(command -v lmp || command -v lmp_serial || true)
fi

# LAMMPS prints "Loop time of T on P procs for N steps with A atoms" and "C% CPU use";
# loop time x CPU use is its CPU time, the figure comparable with ours on a shared machine
run_lammps() {
  (cd "$work" && "$lmp" -in "in.$system" -log log.lammps >stdout.txt 2>&1) || return 1
  local loop atoms cpu_use
  read -r loop atoms < <(awk '/^Loop time of/ {print $4, $12}' "$work/log.lammps" | tail -1)
  atoms=$flowing
  cpu_use=$(awk '/% CPU use/ {sub("%", "", $1); print $1}' "$work/log.lammps" | tail -1)
  awk -v t="$loop" -v c="${cpu_use:-100}" -v a="$atoms" -v n="$steps" 'BEGIN {printf "%.4g", a * n / (t * c / 100)}'
}

best() { tr ' ' '\n' | awk 'NF && $1 > m {m = $1} END {printf "%.4g", m}'; }

ours_all="" theirs_all="" ratios=""
for r in $(seq "$rounds"); do
  this=$(run_ours)
  ours_all="$ours_all $this"
  if [ -n "$lmp" ]; then
    if ! theirs=$(run_lammps); then
      echo "lammps: the run failed (see $work/stdout.txt); no ratio"
      lmp=""
    else
      theirs_all="$theirs_all $theirs"
      ratios="$ratios $(awk -v a="$this" -v b="$theirs" 'BEGIN {printf "%.2f", a / b}')"
    fi
  fi
done
ours=$(echo "$ours_all" | best)
echo "ours:   $ours particle-steps per second, best of:$ours_all ($system${closed:+ $closed}, 1 thread, $steps steps, no coarse-graining)"
if [ -z "$lmp" ] || [ -z "$theirs_all" ]; then
  [ -z "$theirs_all" ] && echo "lammps: could not be installed or run (see $work/apt.log, $work/stdout.txt); no ratio"
  exit 0
fi
theirs=$(echo "$theirs_all" | best)
echo "lammps: $theirs particle-steps per CPU-second, best of:$theirs_all ($steps steps)"
median=$(echo "$ratios" | tr ' ' '\n' | awk 'NF' | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}')
echo "ratio ours/lammps per round:$ratios"
awk -v m="$median" -v a="$ours" -v b="$theirs" 'BEGIN {printf "ratio ours/lammps: %.2f (median of the rounds; best against best %.2f)\n", m, a / b}'
