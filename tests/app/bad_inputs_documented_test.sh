#!/usr/bin/env bash
# The documented bad-input table (docs/testing.md "Bad inputs") is exactly the catalogue's
# (tests/app/bad_input_test.sh --table).
# Usage: bad_inputs_documented_test.sh DOC.md
set -u
here=$(dirname "$0")
doc=$1
expected=$("$here/bad_input_test.sh" --table)
actual=$(sed -n '/<!-- bad-inputs:begin -->/,/<!-- bad-inputs:end -->/p' "$doc" | grep '^| [a-z0-9_]* | `')
if [ "$expected" != "$actual" ]; then
  echo "$doc's bad-input table differs from the catalogue; regenerate the rows with"
  echo "  tests/app/bad_input_test.sh --table"
  diff <(echo "$expected") <(echo "$actual")
  exit 1
fi
echo "$doc's table matches the $(echo "$expected" | wc -l) catalogue entries"
