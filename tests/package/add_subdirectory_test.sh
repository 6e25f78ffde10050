#!/usr/bin/env bash
# package.add_subdirectory_nlde_only: a parent project takes anomdiff by add_subdirectory with
# ANOMDIFF_NLDE_ONLY=ON and no build type (tests/package/subproject/CMakeLists.txt checks that
# the build type stays empty and that only nlde's packages are searched). Then, on the compile
# commands the parent would run: its own file gets C++20 and anomdiff's include directory, but
# not -Werror, the warning flags or the repository root; anomdiff's sources keep -Werror.
#   add_subdirectory_test.sh SOURCE_DIR SCRATCH_DIR
set -euo pipefail
src=$1 scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch"
cmake -S "$src/tests/package/subproject" -B "$scratch" -DANOMDIFF_SOURCE_DIR="$src" \
  -DEXPECTED_BUILD_TYPE= >"$scratch/configure.log" 2>&1 || {
  cat "$scratch/configure.log"
  exit 1
}
/usr/bin/python3 - "$scratch/compile_commands.json" "$src" <<'PY'
import json, sys
commands, src = json.load(open(sys.argv[1])), sys.argv[2]
def command_for(suffix):
    found = [c["command"] for c in commands if c["file"].endswith(suffix)]
    assert found, f"no compile command for {suffix}"
    return found[0].split()
ours = command_for("docs/examples/nlde_example.cpp")
for bad in ("-Werror", "-Wall", "-Wextra", "-Wpedantic", "-I" + src):
    assert bad not in ours, f"the parent's target got {bad}: {' '.join(ours)}"
assert "-std=c++20" in ours or "-std=gnu++20" in ours, f"no C++20: {' '.join(ours)}"
assert any(a.startswith("-I") and a.endswith("/include/anomdiff") for a in ours), ours
theirs = command_for("nlde/grid.cpp")
assert "-Werror" in theirs, f"anomdiff's own sources lost -Werror: {' '.join(theirs)}"
assert not any(c["file"].startswith(src + "/stats/") for c in commands), "stats was built"
print("add_subdirectory: nlde only; the parent's flags:", " ".join(ours))
PY
