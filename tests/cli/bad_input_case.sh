#!/usr/bin/env bash
# One row of the bad-input table (tests/cli/bad_input_cases.txt, issue 14):
#   name | class | exit code | message fragment | paths that must not exist | setup | command
# Runs `setup` (bash; must succeed) and then `command` (bash) in an empty scratch folder, with
# $B the anomdiff binary, $F the fit test data and $N the NLDE test data, and fails unless
#   - the command exits with exactly the code,
#   - for codes 2 to 4: stderr holds exactly one line that is not a warning, in the documented
#     form `anomdiff: <kind>: <message>`, containing the fragment (if one is given),
#   - stderr is at most 4 KiB (no input echoed whole),
#   - none of the listed paths exists afterwards, and no temporary file (*.tmp*, *.probe.*) is
#     left in the scratch folder: nothing partial.
#   bad_input_case.sh ANOMDIFF TABLE NAME SOURCE_DIR SCRATCH_DIR
set -uo pipefail
export B=$1
table=$2 name=$3 src=$4 scratch=$5
export F=$src/tests/stats/data N=$src/tests/nlde/data
fail() { echo "FAIL [$name]: $*" >&2; exit 1; }
trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; printf '%s' "${s%"${s##*[![:space:]]}"}"; }

line=$(grep -E "^$name[[:space:]]*\|" "$table") || fail "no such row in $table"
IFS='|' read -r _ class code fragment absent setup command <<<"$line"
class=$(trim "$class") code=$(trim "$code") fragment=$(trim "$fragment")
absent=$(trim "$absent") setup=$(trim "$setup") command=$(trim "$command")

dir=$scratch/$name
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || fail "cannot make $dir"
if [[ -n $setup ]]; then
  bash -c "set -e; $setup" >setup.log 2>&1 || fail "setup failed: $(cat setup.log)"
fi
timeout 60 bash -c "$command" >stdout.txt 2>stderr.txt </dev/null
rc=$?
echo "[$name] class: $class; exit $rc; stderr: $(head -c 600 stderr.txt)"
[[ $rc == "$code" ]] || fail "exit $rc, expected $code; stderr: $(head -c 2000 stderr.txt)"
size=$(stat -c %s stderr.txt)
((size <= 4096)) || fail "stderr holds $size bytes (> 4 KiB)"
if ((code >= 2 && code <= 4)); then
  errors=$(grep -v '^anomdiff: warning: ' stderr.txt | grep -v '^silo: ' || true)
  lines=$(printf '%s' "$errors" | grep -c '' || true)
  ((lines == 1)) || fail "stderr has $lines error lines, expected 1: $errors"
  [[ $errors =~ ^anomdiff:\ [a-zA-Z\ /]+:\ . ]] || fail "not 'anomdiff: <kind>: ...': $errors"
  if [[ -n $fragment ]]; then
    [[ $errors == *"$fragment"* ]] || fail "the message lacks '$fragment': $errors"
  fi
fi
for p in $absent; do
  [[ ! -e $p && ! -L $p ]] || fail "$p exists afterwards"
done
left=$(find . -name '*.tmp*' -o -name '*.probe.*' -o -name 'anomdiff-probe-*' | head -3)
[[ -z $left ]] || fail "temporary files left: $left"
rm -rf "$dir"
exit 0
