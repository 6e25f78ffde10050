#!/usr/bin/env bash
# All set-up (scripts/setup.sh) and then the main job on its embedded defaults.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" release
cd "$root"
# Until `anomdiff validate` exists, the main job tabulates the seed paper's q = 3/2 profile.
exec "$root/build/release/cli/anomdiff" qgaussian --q 1.5 --unit-variance "$@"
