# Shared by the CLI tests: a temporary directory and a tally of named checks.
# shellcheck shell=bash
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
check() {  # check NAME COMMAND...: counts, and names the failures
  local name=$1; shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $name"; fi
}
finish() {
  echo "$pass passed, $fail failed"
  test "$fail" -eq 0
}
expect_error() {  # expect_error NAME EXPECTED OUTPUT COMMAND...: exit 2, one line naming EXPECTED, OUTPUT not written
  local name=$1 expected=$2 out=$3; shift 3
  "$@" -o "$out" -q > /dev/null 2> "$tmp/$name.err"
  local rc=$?
  check "$name: exit 2" test $rc -eq 2
  check "$name: message" grep -q -- "$expected" "$tmp/$name.err"
  check "$name: one line" test "$(wc -l < "$tmp/$name.err")" -eq 1
  check "$name: nothing written" test ! -e "$out"
}
