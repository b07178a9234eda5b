#!/usr/bin/env bash
# check-outputs.sh BUILD_DIR: every figure (pdf and png), table and report of a profile
# (build/<profile>[-literal]) exists and is non-empty, and every manifest under BUILD_DIR verifies (each output's
# sha256 matches; `plot-data verify-manifests`, which uses io::readVerifiedManifest).
# Exits non-zero on any problem, naming it.
set -u
if [ $# -ne 1 ] || [ ! -d "$1" ]; then
  echo "usage: $0 BUILD_DIR   (e.g. build/smoke)" >&2
  exit 2
fi
dir=$1
here=$(cd "$(dirname "$0")/.." && pwd)
plot_data=${PLOT_DATA:-$here/build/bin/plot-data}
problems=0
fail() { echo "FAILED  $*"; problems=$((problems + 1)); }

# The expected outputs are the Makefile's own list (paper/paper.mk, print-outputs) for
# the profile and protocol the folder's name gives: build/<profile>[-literal].
name=$(basename "$dir")
profile=${name%-literal}
protocol=steady
[ "$profile" = "$name" ] || protocol=literal
expected=$(cd "$here" && env -u MAKEFLAGS -u MAKELEVEL make -s --no-print-directory \
  PROFILE="$profile" PROTOCOL="$protocol" print-outputs) || {
  echo "check-outputs: cannot read the output list for profile '$profile' from the Makefile" >&2
  exit 2
}
[ -n "$expected" ] || fail "the Makefile lists no outputs for profile '$profile'"
for f in $expected; do
  if [ ! -s "$here/$f" ]; then fail "$f is missing or empty"; fi
done
for f in "$dir"/figures/*.pdf "$dir"/paper/report.pdf; do
  [ -s "$f" ] || continue
  head -c 5 "$f" | grep -q '%PDF-' || fail "$f is not a PDF"
done
for f in "$dir"/figures/*.png; do
  [ -s "$f" ] || continue
  [ "$(head -c 4 "$f" | tail -c 3)" = "PNG" ] || fail "$f is not a PNG"
done
leftovers=$(find "$dir" -name '*.tmp' 2>/dev/null)
[ -z "$leftovers" ] || fail "unfinished outputs (.tmp) left: $leftovers"

if [ ! -x "$plot_data" ]; then
  fail "$plot_data not built (make build)"
elif ! "$plot_data" verify-manifests "$dir" > "$dir/check-manifests.log" 2>&1; then
  grep -v '^ok' "$dir/check-manifests.log"
  fail "manifests under $dir do not all verify (see $dir/check-manifests.log)"
fi

if [ "$problems" -ne 0 ]; then
  echo "check-outputs: $problems problem(s) in $dir"
  exit 1
fi
echo "check-outputs: every figure, table and manifest of $dir is present and verifies"
