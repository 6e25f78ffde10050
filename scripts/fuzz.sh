#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build/fuzz (its own CMake configuration: ASan +
# UBSan + libFuzzer instrumentation) and runs each for a fixed budget from its seed corpus:
#   trajectory readers (auto, csv, trackpy, lammps)  tests/stats/fuzz/corpus/<format>/
#   checkpoint / prepared-pile reader (checkpoint)   seeds written by make_checkpoint_seed
#   NLDE --profile reader (nlde_profile)             tests/fuzz/corpus/nlde_profile/
# Inputs are at most 4 KiB, except auto and nlde_profile: 1 MiB, so that long lines and the
# readers' line-length bound are exercised. A crash leaves crash-* files in
# build/fuzz/artifacts/ and makes this script fail; turn each into a regression test. Each
# target's executions and coverage (libFuzzer's final "cov:" and "stat::" lines) are printed
# and kept in build/fuzz/fuzz-summary.txt.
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
formats=(auto csv trackpy lammps)
cmake --build "$build" -j 2 --target "${formats[@]/#/fuzz_trajectory_}" fuzz_checkpoint \
  fuzz_nlde_profile make_checkpoint_seed
mkdir -p "$build/artifacts" "$build/seed-checkpoint" "$build/seed-long"
"$build/tests/fuzz/make_checkpoint_seed" "$build/seed-checkpoint"
# One line of 300 kB in each 1 MiB target's seeds: libFuzzer grows lengths slowly on its own.
{ printf 'id,t,x,y\n1,0,'; printf '%0300000d' 7; printf ',0\n'; } >"$build/seed-long/long_line.csv"
{ printf '0 1\n'; printf '%0300000d' 7; printf ' 1\n'; } >"$build/seed-long/long_line.txt"
: >"$build/fuzz-summary.txt"

run_target() {  # $1 name, $2 executable, $3 seed corpus, $4 max_len, [$5 more seeds]
  local name=$1 exe=$2 seeds=$3 max_len=$4 more=${5:-} work="$build/corpus-$1"
  mkdir -p "$work"
  echo "fuzz: $name for ${budget}s (inputs up to $max_len bytes)" >&2
  "$exe" -max_total_time="$budget" -seed=20261213 -max_len="$max_len" -timeout=10 \
    -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$build/artifacts/$name-" \
    "$work" "$seeds" $more 2>"$build/fuzz-$name.log" ||
    { echo "fuzz: $name failed, see $build/fuzz-$name.log and $build/artifacts/" >&2; exit 1; }
  {
    echo "$name: $(grep -E '^#[0-9]+ +DONE' "$build/fuzz-$name.log" | tail -1)"
    grep -E '^stat::(number_of_executed_units|peak_rss_mb)' "$build/fuzz-$name.log" |
      sed "s/^/$name: /"
  } | tee -a "$build/fuzz-summary.txt" >&2
}

for t in "${formats[@]}"; do
  if [[ $t == auto ]]; then
    run_target "$t" "$build/tests/stats/fuzz/fuzz_trajectory_$t" "$root/tests/stats/fuzz/corpus/$t" \
      1048576 "$build/seed-long"
  else
    run_target "$t" "$build/tests/stats/fuzz/fuzz_trajectory_$t" "$root/tests/stats/fuzz/corpus/$t" \
      4096
  fi
done
run_target checkpoint "$build/tests/fuzz/fuzz_checkpoint" "$build/seed-checkpoint" 65536
run_target nlde_profile "$build/tests/fuzz/fuzz_nlde_profile" "$root/tests/fuzz/corpus/nlde_profile" \
  1048576 "$build/seed-long"
echo "fuzz: all targets ran ${budget}s without a crash (build/fuzz/fuzz-summary.txt)" >&2
