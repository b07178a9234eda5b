#!/usr/bin/env bash
# compare-simd-paths.sh [PROFILE] [PATH]: the pipeline of PROFILE (default smoke) run twice
# by this build, the engine's kernels on the baseline (GR_SIMD=scalar) and on PATH (default
# best: the widest this CPU has; see src/dem/README.md), each from scratch in build/PROFILE,
# kept as build/simd-scalar/PROFILE and build/simd-PATH/PROFILE, then compared file by file
# (compare-outputs.sh). Exit 0: the same results. An existing build/PROFILE is set aside and
# put back.
set -euo pipefail
profile=${1:-smoke}
path=${2:-best}
cd "$(dirname "$0")/.."
make build > /dev/null
saved=""
if [ -e "build/$profile" ]; then
  saved="build/$profile.set-aside-$$"
  mv "build/$profile" "$saved"
fi
restore() { if [ -n "$saved" ]; then rm -rf "build/$profile"; mv "$saved" "build/$profile"; fi; }
trap restore EXIT
for p in scalar "$path"; do
  rm -rf "build/simd-$p/$profile"
  mkdir -p "build/simd-$p"
  start=$(date +%s)
  if ! GR_SIMD=$p make PROFILE="$profile" all > "build/simd-$p/$profile.log" 2>&1; then
    echo "compare-simd-paths: the run on $p failed: build/simd-$p/$profile.log" >&2
    exit 1
  fi
  echo "compare-simd-paths: $profile on $p in $(( $(date +%s) - start )) s" \
       "($(grep -ho '"simd_path": "[a-z0-9_]*"' -r "build/$profile/runs" | sort | uniq -c | tr -s ' ' | head -1))"
  mv "build/$profile" "build/simd-$p/$profile"
done
bash tools/compare-outputs.sh "build/simd-scalar/$profile" "build/simd-$path/$profile"
