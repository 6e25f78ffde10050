#!/usr/bin/env bash
# All set-up (scripts/setup.sh) and then the whole default test suite of one build preset
# (default: release). Excludes the `long` label; run those with
#   ctest --test-dir build/release -L long   (the presets exclude `long`)
set -euo pipefail
preset="${1:-release}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" "$preset"
cd "$root"
ctest --preset "$preset" -j "$(nproc 2>/dev/null || echo 2)"
