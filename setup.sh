#!/usr/bin/env bash
# One-command set-up for mlf on Debian 12: installs the Debian packages the project needs
# (once; a second run installs nothing) and builds the Release configuration into build/.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  build-essential g++ cmake ninja-build pkg-config git
  libeigen3-dev libceres-dev libgsl-dev
  libhdf5-dev hdf5-tools libfftw3-dev
  libtomlplusplus-dev libcli11-dev libfmt-dev libspdlog-dev nlohmann-json3-dev libmuparser-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libgomp1 libopenmpi-dev openmpi-bin
  python3 python3-matplotlib python3-h5py python3-numpy
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${#missing[@]} Debian package(s): ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ ! -f build/CMakeCache.txt ]; then
  cmake --preset release
fi
cmake --build build --parallel "$(nproc)"
echo "setup.sh: build/mlf is ready"
