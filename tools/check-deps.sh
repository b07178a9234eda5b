#!/usr/bin/env bash
# Exit 0 when every package of tools/install-deps.sh is installed (so `make` installs
# only on a machine that lacks something).
set -u
here=$(cd "$(dirname "$0")" && pwd)
packages=$(sed -n '/^PACKAGES=(/,/^)/p' "$here/install-deps.sh" | grep -v '^PACKAGES=(\|^)' | tr -s ' \n' ' ')
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || { echo "missing package: $p"; exit 1; }
done
exit 0
