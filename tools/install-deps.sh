#!/usr/bin/env bash
# Installs every Debian 12 package the pipeline needs (build, tests, figures, report).
# Run as root (or with sudo available). Safe to re-run: apt-get skips what is present.
set -euo pipefail
PACKAGES=(
  build-essential cmake pkg-config git
  libeigen3-dev libhwy-dev libceres-dev libsuitesparse-dev libhdf5-dev hdf5-tools nlohmann-json3-dev libssl-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  texlive-latex-base texlive-latex-recommended texlive-latex-extra poppler-utils
)
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${PACKAGES[@]}"
