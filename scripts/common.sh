# Shared by demo.sh and test.sh: where things are, and a configure+build step.
# shellcheck shell=bash
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)

# build DIR [cmake options...]: configure and build; on failure show the log's tail.
build() {
  local dir=$1; shift
  mkdir -p "$dir"
  echo "build: configuring $dir"
  cmake -S "$root" -B "$dir" "$@" > "$dir/configure.log" 2>&1 || { tail -n 40 "$dir/configure.log" >&2; return 1; }
  echo "build: compiling ($jobs jobs, log in $dir/build.log)"
  cmake --build "$dir" -j "$jobs" > "$dir/build.log" 2>&1 || { grep -E 'error|Error' -A3 "$dir/build.log" | head -n 60 >&2; return 1; }
  if grep -q 'warning:' "$dir/build.log"; then grep 'warning:' "$dir/build.log" >&2; fi
}

# The sanitizer build in build-asan/: clang with AddressSanitizer + UBSan, tests and fuzz targets
# (tests/fuzz/, libFuzzer), one build for both. Line tables are all the debug information the
# sanitizers' reports use (file and line of each frame), and they compile faster than full -g.
sanitized_dir="$root/build-asan"
sanitized_options=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG"
                   -DCMAKE_CXX_COMPILER=clang++ -DPLATOON_BUILD_TESTS=ON
                   -DPLATOON_BUILD_BENCHMARKS=OFF -DPLATOON_SANITIZE=ON -DPLATOON_FUZZ=ON)
