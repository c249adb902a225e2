#!/usr/bin/env bash
# The README's bad-input table is exactly the catalogue's (tests/app/bad_input_test.sh --table).
# Usage: bad_inputs_documented_test.sh README
set -u
here=$(dirname "$0")
expected=$("$here/bad_input_test.sh" --table)
actual=$(sed -n '/<!-- bad-inputs:begin -->/,/<!-- bad-inputs:end -->/p' "$1" | grep '^| [a-z0-9_]* | `')
if [ "$expected" != "$actual" ]; then
  echo "README.md's bad-input table differs from the catalogue; regenerate the rows with"
  echo "  tests/app/bad_input_test.sh --table"
  diff <(echo "$expected") <(echo "$actual")
  exit 1
fi
echo "README table matches the $(echo "$expected" | wc -l) catalogue entries"
