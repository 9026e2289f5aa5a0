#!/usr/bin/env bash
# Install the Debian 12 packages slipscale needs (DESIGN.md §3). Idempotent; run as root.
set -euo pipefail
packages=(
  cmake g++ make ccache clang-format
  trilinos-all-dev libptscotch-dev libscotch-dev
  libopenmpi-dev openmpi-bin
  libmetis-dev libhdf5-openmpi-dev libyaml-cpp-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev libboost-dev
  libopenblas-dev
  python3 python3-numpy python3-matplotlib python3-h5py python3-yaml
  paraview python3-paraview xvfb xauth procps
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-debian-deps: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-debian-deps: all packages present"
fi
