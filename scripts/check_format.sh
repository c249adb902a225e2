#!/usr/bin/env bash
# Checks that our C++ sources follow .clang-format (clang-format 14, as CI has it).
#   scripts/check_format.sh         lists the files that differ, with the first lines of the diff; exit 1 if any
#   scripts/check_format.sh --fix   formats them in place
set -euo pipefail
cd "$(dirname "$0")/.."
format=$(command -v clang-format-14 || true)  # another version formats otherwise
[ -n "$format" ] || { echo "check_format.sh: clang-format-14 is not installed (scripts/install-deps.sh installs it)"; exit 2; }
mapfile -t files < <(git ls-files -- 'lib/*.cpp' 'lib/*.hpp' 'lib/*.hpp.in' 'app/*.cpp' 'app/*.hpp' 'ros/*.cpp' 'ros/*.hpp' \
  'tests/*.cpp' 'tests/*.hpp' 'bench/*.cpp' 'examples/*.cpp' | grep -v '\.in$')
if [ "${1:-}" = "--fix" ]; then
  "$format" -i --style=file "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! diff -q "$f" <("$format" --style=file "$f") > /dev/null; then
    echo "$f: not formatted (scripts/check_format.sh --fix):"
    diff "$f" <("$format" --style=file "$f") | head -6 || true
    bad=$((bad + 1))
  fi
done
echo "check_format.sh: ${#files[@]} files, $bad not formatted"
[ "$bad" -eq 0 ]
