#!/usr/bin/env bash
# check-outputs.sh BUILD_DIR: every figure (pdf and png), table and report of a profile
# exists and is non-empty, and every manifest under BUILD_DIR verifies (each output's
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

figures="snapshots bin_flow_maps eps_map_and_distribution alpha_distribution_and_map
  shear_stress_symmetry flow_type_streamlines mu_of_I incline_number_density inverse_eta_bar_of_I
  u_bar2_of_I inverse_eta_hat_of_I incline_velocity_profiles phi_of_I normal_stress_differences
  scaled_pressure_and_fluctuation inverse_Phat_of_I steady_state_approach fit_residuals"
expected=""
for f in $figures; do expected="$expected figures/$f.pdf figures/$f.png"; done
expected="$expected tables/phi_fit_parameters.tex tables/phi_fit_parameters.txt tables/verify.tex
  tables/steadiness.tex tables/steadiness.txt
  verify.txt paper/numbers.tex paper/report.pdf"
for f in $expected; do
  if [ ! -s "$dir/$f" ]; then fail "$dir/$f is missing or empty"; fi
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
