#!/usr/bin/env bash
# Same-moment A/B of engine builds on one system, 1 and 2 threads: the builds run in
# turn, ROUNDS times, so each round compares them within a minute of each other (on a
# shared machine the host's load comes and goes between minutes, not within one).
# Per run it prints the 1- and 2-thread rates (particle-steps/s, engine time), the
# scaling, the chunks taken from the other thread's run, the wait at the end of a
# parallel region (us per pass), and the 2-thread rate as a share of two 1-thread
# runs side by side in the same minute: the steadier figure of the two; and how long a
# cache line took from one core to the other just before the 2-thread run (the host
# decides that, and the 2-thread figure follows it: bench/README).
# usage: bench/ab_threads.sh SYSTEM ROUNDS ENGINE_BENCH [ENGINE_BENCH ...]
#   SYSTEM: bin or incline; each ENGINE_BENCH a path to an engine-bench binary
#   the steady states come from build/bench (CACHE=... to change)
set -euo pipefail
if [ $# -lt 3 ] || [ "$1" = "--help" ] || [ "$1" = "-h" ]; then
  sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'
  [ $# -ge 1 ] && [ "$1" != "--help" ] && [ "$1" != "-h" ] && exit 2
  exit 0
fi
system=$1
rounds=$2
shift 2
case "$system" in bin | incline) ;; *) echo "ab_threads: SYSTEM is '$system'; bin or incline" >&2; exit 2 ;; esac
if ! [[ "$rounds" =~ ^[1-9][0-9]*$ ]]; then echo "ab_threads: ROUNDS is '$rounds'; a whole number >= 1" >&2; exit 2; fi
for b in "$@"; do [ -x "$b" ] || { echo "ab_threads: '$b' is not an executable engine-bench" >&2; exit 2; }; done
cache=${CACHE:-build/bench}
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg); $system, $rounds rounds"
printf '%-28s %10s %10s %8s %8s %10s %8s %8s\n' build "1 thread" "2 threads" scaling taken "end wait" "of 2x1" "line ns"
for _ in $(seq "$rounds"); do
  for b in "$@"; do
    if ! out=$(OMP_NUM_THREADS=2 "$b" --cache "$cache" --system "$system" --threads 1,2 --steps 3000 2>&1); then
      echo "ab_threads: $b failed:" >&2
      tail -n 5 <<<"$out" >&2
      exit 1
    fi
    one=$(awk '/^threads 1 / {print $6; exit}' <<<"$out")
    two=$(awk '/^threads 2 / {print $6; exit}' <<<"$out")
    scaling=$(grep -oE 'scaling vs 1 thread: [0-9.]+x' <<<"$out" | grep -oE '[0-9.]+x' || echo -)
    taken=$(grep -oE '[0-9.]+ chunks taken' <<<"$out" | grep -oE '^[0-9.]+' || echo -)
    wait=$(grep -oE '[0-9.]+ us waiting at the end' <<<"$out" | grep -oE '^[0-9.]+' || echo -)
    share=$(grep -oE 'reach [0-9]+%' <<<"$out" | grep -oE '[0-9]+%' || echo -)
    line=$(grep -oE 'cache line takes [0-9]+ ns' <<<"$out" | grep -oE '[0-9]+' || echo -)
    name=$b
    [ ${#name} -gt 28 ] && name="...${name: -25}"
    printf '%-28s %10s %10s %8s %8s %10s %8s %8s\n' "$name" "$one" "$two" "$scaling" "$taken" "$wait" "$share" "$line"
  done
done
