#!/usr/bin/env bash
# compare-outputs.sh DIR_A DIR_B: are two build/<profile> folders the same results?
# Every HDF5 file is compared by content (h5diff: the files hold object times), every
# text, table and PNG file byte for byte (the report's numbers but for its program-version
# macro); manifests (wall times, machine, version) and PDFs (creation dates) are skipped. Lists each difference; exits 1 if there is one.
set -u
if [ $# -ne 2 ] || [ ! -d "$1" ] || [ ! -d "$2" ]; then
  echo "usage: $0 DIR_A DIR_B   (e.g. a saved build/smoke and build/smoke)" >&2
  exit 2
fi
a=$1 b=$2 differ=0 same=0
while IFS= read -r f; do
  case "$f" in
    *.manifest.json|*.pdf|*.log|*.tmp|*check-manifests.log) continue ;;
  esac
  if [ ! -e "$b/$f" ]; then echo "only in $a: $f"; differ=$((differ + 1)); continue; fi
  case "$f" in
    *.h5) h5diff -q "$a/$f" "$b/$f" > /dev/null 2>&1 ;;
    # the report's macro of the program version (the source tree's commit when the stages
    # ran) is provenance, not a result
    *numbers.tex) cmp -s <(grep -v 'newcommand{\\programVersion}' "$a/$f") <(grep -v 'newcommand{\\programVersion}' "$b/$f") ;;
    *) cmp -s "$a/$f" "$b/$f" ;;
  esac
  if [ $? -eq 0 ]; then same=$((same + 1)); else echo "differs: $f"; differ=$((differ + 1)); fi
done < <(cd "$a" && find . -type f | sed 's|^\./||' | sort)
while IFS= read -r f; do
  case "$f" in *.manifest.json|*.pdf|*.log|*.tmp) continue ;; esac
  [ -e "$a/$f" ] || { echo "only in $b: $f"; differ=$((differ + 1)); }
done < <(cd "$b" && find . -type f | sed 's|^\./||' | sort)
echo "compare-outputs: $same files identical, $differ differ or are missing"
[ "$differ" -eq 0 ]
