#!/usr/bin/env bash
# Runs one entry of the bad-input catalogue (bad_inputs.sh) as a user would, in a fresh directory:
# the app must exit with the entry's code (2 unless stated), print exactly one line on stderr that
# contains the expected message and nothing on stdout, and leave no file behind that was not there
# after the entry's setup.
# Usage: bad_input_test.sh ID BIN_DIR DATA_DIR
#        bad_input_test.sh --table          prints the docs/testing.md table of every entry
set -u
here=$(cd "$(dirname "$0")" && pwd)
fixtures="$here/bad_inputs"
want=$1
bin=${2:-}
data=${3:-}

table() {  # the rows of docs/testing.md's table: id, app, input, message
  printf '| %s | `%s` | %s | `%s` |\n' "$1" "$2" "$3" "$4"
}

run_entry() {  # run_entry ID APP DESCRIPTION EXPECTED EXIT SETUP ARGS...
  local id=$1 app=$2 expected=$4 code=$5 setup=$6
  shift 6
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  cd "$work" || exit 1
  eval "$setup" || { echo "FAIL $id: setup failed"; exit 1; }
  find . | sort > "$work.before"
  "$bin/$app" "$@" > "$work.out" 2> "$work.err" < /dev/null
  local rc=$?
  find . | sort > "$work.after"
  local ok=1
  if [ "$rc" -ne "$code" ]; then echo "FAIL $id: exit $rc, expected $code"; ok=0; fi
  if [ "$(wc -l < "$work.err")" -ne 1 ]; then echo "FAIL $id: stderr is $(wc -l < "$work.err") lines, expected 1"; ok=0; fi
  if ! grep -qF -- "$expected" "$work.err"; then echo "FAIL $id: message does not contain: $expected"; ok=0; fi
  if [ -s "$work.out" ]; then echo "FAIL $id: something on stdout: $(head -c 200 "$work.out")"; ok=0; fi
  if ! diff -u "$work.before" "$work.after" > "$work.diff"; then echo "FAIL $id: files left behind:"; grep '^+\.' "$work.diff"; ok=0; fi
  echo "stderr: $(cat "$work.err")"
  rm -f "$work.before" "$work.after" "$work.out" "$work.err" "$work.diff"
  [ "$ok" -eq 1 ] && echo "PASS $id"
  [ "$ok" -eq 1 ]
  exit
}

found=0
# bad_input ID APP 'DESCRIPTION' 'EXPECTED MESSAGE' EXIT 'SETUP' ARGS...
#   ARGS run in a fresh empty directory (the current one) after SETUP; $data is the repo's data/,
#   $fixtures holds tests/app/bad_inputs/. Outputs should go to a relative path such as `out`.
bad_input() {
  if [ "$want" = "--table" ]; then table "$1" "$2" "$3" "$4"; return; fi
  if [ "$1" = "$want" ]; then found=1; run_entry "$@"; fi
}
source "$here/bad_inputs.sh"
if [ "$want" != "--table" ] && [ "$found" -eq 0 ]; then echo "no catalogue entry '$want'"; exit 1; fi
