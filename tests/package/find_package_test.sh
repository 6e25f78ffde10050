#!/usr/bin/env bash
# package.find_package: installs this build into a fresh prefix (cmake --install), then builds
# docs/examples/nlde_example.cpp as an outside project two ways and runs it:
#  1. docs/examples/consumer (find_package(anomdiff CONFIG REQUIRED COMPONENTS nlde)), set to
#     C++17 (C++20 must come from anomdiff::nlde); it must not have searched GSL, FFTW or
#     nlohmann_json (nlde needs SUNDIALS and Boost.Math only);
#  2. g++ with `pkg-config --cflags --libs anomdiff-nlde`.
# Each program must exit 0 (its L1 error is below 1e-4) and print the installed version.
# With PYTHON_SITE (the build had the Python module), the installed package must import from
# PREFIX/PYTHON_SITE, not from the build tree, and compute.
# LINK_FLAGS: what a consumer must add to link this build's archives (the sanitizer build's
# -fsanitize=..., which anomdiff's targets do not carry to consumers).
#   find_package_test.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR VERSION [PYTHON_SITE] [LINK_FLAGS]
set -euo pipefail
build=$1 src=$2 scratch=$3 version=$4 site=${5:-} link_flags=${6:-}
rm -rf "$scratch" && mkdir -p "$scratch"
prefix=$scratch/prefix
cmake --install "$build" --prefix "$prefix" >"$scratch/install.log"

config=$(find "$prefix" -name anomdiffConfig.cmake)
[[ -n $config ]] || { echo "no anomdiffConfig.cmake under $prefix" >&2; exit 1; }
[[ -f $prefix/include/anomdiff/nlde/nlde_solve.hpp ]] || { echo "headers not installed" >&2; exit 1; }
[[ -f $prefix/include/anomdiff/anomdiff_version.hpp ]] || { echo "no version header" >&2; exit 1; }
[[ -x $prefix/bin/anomdiff ]] || { echo "the command is not installed" >&2; exit 1; }
if command -v help2man >/dev/null; then
  [[ -s $prefix/share/man/man1/anomdiff.1 ]] || { echo "no man page installed" >&2; exit 1; }
fi

check_run() {  # check_run PROGRAM
  local out
  out=$("$1") || { echo "$1 failed: $out" >&2; exit 1; }
  grep -q "^anomdiff $version" <<<"$out" || { echo "$1 does not print 'anomdiff $version': $out" >&2; exit 1; }
  grep -q "gamma measured" <<<"$out" || { echo "$1 printed no result: $out" >&2; exit 1; }
  echo "$out"
}

cmake -S "$src/docs/examples/consumer" -B "$scratch/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_STANDARD=17 -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXE_LINKER_FLAGS="$link_flags" \
  >"$scratch/consumer.log" 2>&1 || {
  cat "$scratch/consumer.log" >&2
  exit 1
}
for cached in GSL_INCLUDE_DIR nlohmann_json_DIR Eigen3_DIR FFTW3_FOUND; do
  if grep -q "^$cached[:=]" "$scratch/consumer/CMakeCache.txt"; then
    echo "COMPONENTS nlde searched more than SUNDIALS and Boost: $cached is cached" >&2
    exit 1
  fi
done
cmake --build "$scratch/consumer" >>"$scratch/consumer.log" 2>&1 || {
  cat "$scratch/consumer.log" >&2
  exit 1
}
check_run "$scratch/consumer/nlde_example"

export PKG_CONFIG_PATH
PKG_CONFIG_PATH=$(dirname "$(find "$prefix" -name anomdiff-nlde.pc)")
[[ $(pkg-config --modversion anomdiff-nlde) == "$version" ]] || { echo "pc version" >&2; exit 1; }
# shellcheck disable=SC2046  # the flags are words
g++ -O1 "$src/docs/examples/nlde_example.cpp" -o "$scratch/nlde_example_pc" \
  $(pkg-config --cflags --libs anomdiff-nlde) $link_flags
check_run "$scratch/nlde_example_pc"

if [[ -n $site ]]; then
  PYTHONPATH=$prefix/$site /usr/bin/python3 - "$prefix" "$version" <<'PY'
import sys
import anomdiff
prefix, version = sys.argv[1], sys.argv[2]
assert anomdiff.__file__.startswith(prefix), anomdiff.__file__
assert anomdiff.__version__ == version, anomdiff.__version__
assert abs(anomdiff.qgaussian.variance(1.5, 1.0) - 2.0) < 1e-15  # 1 / (5 - 3 q)
print("installed Python module:", anomdiff.__file__)
PY
fi
