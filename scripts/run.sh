#!/usr/bin/env bash
# All set-up (scripts/setup.sh) and then the main job on its embedded defaults: the quick
# verification and validation report (anomdiff validate --quick) in ./validation-report/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" release
cd "$root"
exec "$root/build/release/cli/anomdiff" validate --quick --out "$root/validation-report" "$@"
