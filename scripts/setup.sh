#!/usr/bin/env bash
# Installs the Debian packages anomdiff needs, only when one is missing, then configures and
# builds the given CMake preset (default: release). Idempotent: with everything present it
# installs nothing and re-runs only the incremental build.
#
#   scripts/setup.sh [PRESET]        PRESET in {release, debug, asan-ubsan}
set -euo pipefail

readonly PACKAGES=(
  cmake g++ make pkg-config git
  libeigen3-dev libsundials-dev libgsl-dev libboost-dev libgtest-dev
  libcli11-dev nlohmann-json3-dev gnuplot-nox libhwy-dev
  python3 python3-numpy python3-scipy
  libfftw3-dev python3-mdanalysis clang-14 libclang-rt-14-dev libomp-14-dev
  lammps
  libopenmpi-dev openmpi-bin
  zlib1g-dev libhdf5-dev python3-pybind11 pybind11-dev python3-pytest python3-pandas python3-h5py help2man
)

missing=()
for pkg in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]} > 0)); then
  echo "setup: installing missing Debian packages: ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: must run as root to install packages (or install them yourself)" >&2
    exit 2
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

preset="${1:-release}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$jobs"
