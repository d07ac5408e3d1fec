#!/usr/bin/env bash
# Installs the Debian 12 packages rheodem needs to build, test and plot. Idempotent: installs
# only what is missing, so a second run costs a few dpkg queries.
set -euo pipefail
pkgs=(cmake ninja-build g++ make libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev
      libeigen3-dev libboost-dev libgtest-dev libbenchmark-dev python3-matplotlib python3-numpy openmpi-bin
      libopenmpi-dev clang libclang-rt-14-dev pybind11-dev python3-dev python3-pandas libnlopt-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
