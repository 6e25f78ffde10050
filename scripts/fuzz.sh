#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build/fuzz (its own CMake configuration: ASan +
# UBSan + libFuzzer instrumentation) and runs each for a fixed budget from its seed corpus:
#   trajectory readers (auto, csv, trackpy, lammps,  tests/stats/fuzz/corpus/<format>/
#   xyz, gzip: the gzip decoder, then auto; stream:  (stream: auto's)
#   auto into the streamed aging MSD)
#   checkpoint / prepared-pile reader (checkpoint)   seeds written by make_checkpoint_seed
#   NLDE --profile reader (nlde_profile)             tests/fuzz/corpus/nlde_profile/
#   H5MD reader (h5md: structure-aware, the input     seeds written below
#   chooses a well-formed HDF5 file's contents)
# Inputs are at most 4 KiB, except auto and nlde_profile: 1 MiB + 64 KiB, so that a line of
# more than the readers' 1 MiB bound fits in one input; each of the two gets seeds with lines of
# 300 kB, of exactly 1 MiB (accepted) and of 1 MiB + 1 byte (refused), which libFuzzer's
# mutations cut to both sides of the bound. A crash leaves crash-* files in
# build/fuzz/artifacts/ and makes this script fail; turn each into a regression test. Each
# target's executions and coverage (from libFuzzer's final "DONE ... cov: N ft: M corp: ..."
# line and its stat:: lines) are printed as one line and kept in build/fuzz/fuzz-summary.txt.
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
formats=(auto csv trackpy lammps xyz gzip stream)
cmake --build "$build" -j 2 --target "${formats[@]/#/fuzz_trajectory_}" fuzz_checkpoint \
  fuzz_nlde_profile fuzz_h5md make_checkpoint_seed
mkdir -p "$build/artifacts" "$build/seed-checkpoint" "$build/seed-long" "$build/seed-h5md"
# The H5MD target reads its input as choices (tests/stats/fuzz/h5md_fuzzer.cpp): a few fixed
# byte strings to start from (one group with every dataset, two groups, small values).
printf '\x01\x03\x02\x03\x7d\x04\x04\x04\x04\x04\x04' >"$build/seed-h5md/all_datasets"
printf '\x00\x01\x01\x04\x01\x25\x00\x05\x06\x07' >"$build/seed-h5md/with_ids"
printf '\x01\x00\x05\x05\x02\x2f' >"$build/seed-h5md/two_groups"
"$build/tests/fuzz/make_checkpoint_seed" "$build/seed-checkpoint"
# One line of 300 kB in each 1 MiB target's seeds: libFuzzer grows lengths slowly on its own.
# Lines (without the line end) of 300 kB, of 1 MiB exactly and of 1 MiB + 1 byte.
long_line() {  # $1 prefix, $2 digits, $3 suffix: prefix, then digits, then suffix form one line
  printf '%s' "$1"
  printf "%0$2d" 7
  printf '%s\n' "$3"
}
rm -f "$build"/seed-long/*
long_line '1,0,' 300000 ',0' | cat <(printf 'id,t,x,y\n') - >"$build/seed-long/long_line.csv"
long_line '1,0,' $((1048576 - 6)) ',0' | cat <(printf 'id,t,x,y\n') - >"$build/seed-long/bound.csv"
long_line '1,0,' $((1048576 - 5)) ',0' | cat <(printf 'id,t,x,y\n') - >"$build/seed-long/over.csv"
long_line '' 300000 ' 1' | cat <(printf '0 1\n') - >"$build/seed-long/long_line.txt"
long_line '' $((1048576 - 2)) ' 1' | cat <(printf '0 1\n') - >"$build/seed-long/bound.txt"
long_line '' $((1048576 - 1)) ' 1' | cat <(printf '0 1\n') - >"$build/seed-long/over.txt"
long_max_len=$((1048576 + 65536))
: >"$build/fuzz-summary.txt"

run_target() {  # $1 name, $2 executable, $3 seed corpus, $4 max_len, [$5 more seeds]
  local name=$1 exe=$2 seeds=$3 max_len=$4 more=${5:-} work="$build/corpus-$1"
  mkdir -p "$work"
  echo "fuzz: $name for ${budget}s (inputs up to $max_len bytes)" >&2
  "$exe" -max_total_time="$budget" -seed=20261213 -max_len="$max_len" -timeout=10 \
    -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$build/artifacts/$name-" \
    "$work" "$seeds" $more 2>"$build/fuzz-$name.log" ||
    { echo "fuzz: $name failed, see $build/fuzz-$name.log and $build/artifacts/" >&2; exit 1; }
  # libFuzzer separates "#N" from "DONE" by a tab: match any blank.
  local log="$build/fuzz-$name.log" done_line execs rss coverage
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 || true)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
  coverage=$(sed -nE 's/.*DONE[[:space:]]+cov: ([0-9]+) ft: ([0-9]+) corp: ([^ ]+).*/cov \1, ft \2, corpus \3/p' \
    <<<"$done_line")
  echo "$name: ${execs:-?} execs in ${budget}s, ${coverage:-no DONE line in $log}, peak rss ${rss:-?} MB, max_len $max_len" |
    tee -a "$build/fuzz-summary.txt" >&2
}

for t in "${formats[@]}"; do
  if [[ $t == auto ]]; then
    run_target "$t" "$build/tests/stats/fuzz/fuzz_trajectory_$t" "$root/tests/stats/fuzz/corpus/$t" \
      "$long_max_len" "$build/seed-long"
  elif [[ $t == stream ]]; then
    run_target "$t" "$build/tests/stats/fuzz/fuzz_trajectory_$t" "$root/tests/stats/fuzz/corpus/auto" \
      4096
  else
    run_target "$t" "$build/tests/stats/fuzz/fuzz_trajectory_$t" "$root/tests/stats/fuzz/corpus/$t" \
      4096
  fi
done
run_target checkpoint "$build/tests/fuzz/fuzz_checkpoint" "$build/seed-checkpoint" 65536
run_target h5md "$build/tests/stats/fuzz/fuzz_h5md" "$build/seed-h5md" 4096
run_target nlde_profile "$build/tests/fuzz/fuzz_nlde_profile" "$root/tests/fuzz/corpus/nlde_profile" \
  "$long_max_len" "$build/seed-long"
echo "fuzz: all targets ran ${budget}s without a crash (build/fuzz/fuzz-summary.txt)" >&2
