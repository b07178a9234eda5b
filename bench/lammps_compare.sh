#!/usr/bin/env bash
# Side-by-side: our engine and LAMMPS (pair_style gran/hooke) on the same closed-base bin
# steady state, the same dt and number of steps, 1 thread each; prints the ratio.
# LAMMPS cannot cut a slot outlet into fix wall/gran, so both run with a closed flat base.
# Installs Debian's lammps package here only, if lmp / lmp_serial is missing; if LAMMPS
# cannot be installed or run, says so and exits 0 after printing our own figure.
# usage: bench/lammps_compare.sh [BUILD_DIR] [STEPS]
set -euo pipefail
build=${1:-build}
steps=${2:-2000}
work="$build/bench/lammps"
mkdir -p "$work"
export OMP_NUM_THREADS=1

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/bench/lammps-input" --out-dir "$work" --steps "$steps" --cache "$build/bench" >/dev/null
ours=$("$build/bench/engine-bench" --system bin --closed-base --steps "$steps" --threads 1 --cache "$build/bench" |
       awk "/^threads 1/ {print \$6; exit}")
# the engine's own time (engine-bench leaves the coarse-graining out of it: LAMMPS does none)
echo "ours:   $ours particle-steps per second (closed-base bin, 1 thread, $steps steps, no coarse-graining)"

lmp=$(command -v lmp || command -v lmp_serial || true)
if [ -z "$lmp" ]; then
  echo "lammps: not installed; trying apt-get install -y lammps"
  (apt-get install -y lammps >"$work/apt.log" 2>&1 || { apt-get update >>"$work/apt.log" 2>&1 &&
    apt-get install -y lammps >>"$work/apt.log" 2>&1; }) || true
  lmp=$(command -v lmp || command -v lmp_serial || true)
fi
if [ -z "$lmp" ]; then
  echo "lammps: could not be installed (see $work/apt.log); no ratio"
  exit 0
fi
if ! (cd "$work" && "$lmp" -in in.bin -log log.lammps >stdout.txt 2>&1); then
  echo "lammps: the run failed (see $work/stdout.txt); no ratio"
  exit 0
fi
# LAMMPS prints "Loop time of T on P procs for N steps with A atoms" and "C% CPU use";
# loop time x CPU use is its CPU time, the figure comparable with ours on a shared machine
read -r loop atoms < <(awk '/^Loop time of/ {print $4, $12}' "$work/log.lammps" | tail -1)
cpu_use=$(awk '/% CPU use/ {sub("%", "", $1); print $1}' "$work/log.lammps" | tail -1)
theirs=$(awk -v t="$loop" -v c="${cpu_use:-100}" -v a="$atoms" -v n="$steps" 'BEGIN {printf "%.4g", a * n / (t * c / 100)}')
echo "lammps: $theirs particle-steps per CPU-second (loop $loop s wall at ${cpu_use:-?}% CPU, $atoms atoms)"
awk -v a="$ours" -v b="$theirs" 'BEGIN {printf "ratio ours/lammps: %.2f\n", a / b}'
