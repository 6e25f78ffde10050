#!/usr/bin/env bash
# Builds the libFuzzer targets of the trajectory readers with clang in build/fuzz (its own
# CMake configuration: ASan + UBSan + libFuzzer instrumentation) and runs each for a fixed
# budget from the seed corpus in tests/stats/fuzz/corpus/. A crash leaves crash-* files in
# build/fuzz/artifacts/ and makes this script fail; turn each into a regression test.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET]     (default 20)
set -euo pipefail
budget="${1:-20}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/fuzz"
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1"
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DANOMDIFF_FUZZ=ON -DANOMDIFF_WERROR=OFF >/dev/null
targets=(auto csv trackpy lammps)
cmake --build "$build" -j 2 --target "${targets[@]/#/fuzz_trajectory_}"
mkdir -p "$build/artifacts"
for t in "${targets[@]}"; do
  work="$build/corpus-$t"
  mkdir -p "$work"
  echo "fuzz: $t for ${budget}s" >&2
  "$build/tests/stats/fuzz/fuzz_trajectory_$t" -max_total_time="$budget" -seed=20261213 \
    -max_len=4096 -timeout=10 -artifact_prefix="$build/artifacts/$t-" \
    "$work" "$root/tests/stats/fuzz/corpus/$t" 2>"$build/fuzz-$t.log" ||
    { echo "fuzz: $t failed, see $build/fuzz-$t.log and $build/artifacts/" >&2; exit 1; }
done
echo "fuzz: all targets ran ${budget}s without a crash" >&2
