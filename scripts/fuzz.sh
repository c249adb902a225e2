#!/usr/bin/env bash
# Fuzzes the libFuzzer targets (tests/fuzz/) in the ASan + UBSan build (build-asan/, configured
# and built here as `PLATOON_SANITIZE=ON scripts/test.sh` does, if it is not there yet).
#   scripts/fuzz.sh [SECONDS] [TARGET...]   each target (default: all) for SECONDS (default 30)
#   PLATOON_FUZZ_FLAGS=-runs=1000000 scripts/fuzz.sh 1200 scenario   stops at whichever comes first
# The seed corpus tests/fuzz/corpus/TARGET/ is only read; new inputs go to build-asan/fuzz/TARGET/corpus/.
# A crash is saved as build-asan/fuzz/TARGET/crash-* and fails the script. For each target it
# prints the executions and libFuzzer's final coverage (cov: edges, ft: features).
set -euo pipefail
source "$(dirname "$0")/common.sh"

seconds=${1:-30}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario camera_xml camera_yaml track_csv decode_track pixels_track)

if [ ! -f "$sanitized_dir/CMakeCache.txt" ]; then
  "$root/scripts/install-deps.sh"
  build "$sanitized_dir" "${sanitized_options[@]}"
fi
cmake --build "$sanitized_dir" -j "$jobs" --target "${targets[@]/#/fuzz_}" > "$sanitized_dir/fuzz-build.log" 2>&1 ||
  { tail -n 40 "$sanitized_dir/fuzz-build.log" >&2; exit 1; }

# fuzz_target T: fuzzes T; its lines for the report go to build-asan/fuzz/T/report, and
# build-asan/fuzz/T/failed marks a failure.
fuzz_target() {
  local t=$1 out="$sanitized_dir/fuzz/$1" status=0
  mkdir -p "$out/corpus"
  rm -f "$out"/sanitizer.*
  # The sanitizers' reports go to files too: a crash while the code under test has silenced stderr
  # (OpenCV's decoders run that way) would otherwise leave no trace in the log.
  # shellcheck disable=SC2086  # PLATOON_FUZZ_FLAGS holds several flags
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}log_path=$out/sanitizer" \
  UBSAN_OPTIONS="${UBSAN_OPTIONS:+$UBSAN_OPTIONS:}log_path=$out/sanitizer" \
  "$sanitized_dir/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix="$out/" ${PLATOON_FUZZ_FLAGS:-} "$out/corpus" "$root/tests/fuzz/corpus/$t" > "$out/fuzz.log" 2>&1 || status=$?
  if [ "$status" -ne 0 ]; then
    touch "$out/failed"
    {
      # The exit status says how it ended (>128: killed by signal status-128); the log's tail says why.
      echo "fuzz: $t: FAILED with exit status $status (log: $out/fuzz.log), its last lines:"
      tail -n 25 "$out/fuzz.log" | cut -c 1-300 || true
      for f in "$out"/sanitizer.*; do [ -e "$f" ] && { echo "$f:"; head -n 30 "$f" | cut -c 1-300; }; done
      ls "$out"/crash-* "$out"/timeout-* "$out"/oom-* "$out"/leak-* 2>/dev/null || true
    } > "$out/report"
    return
  fi
  local runs time_s last cov ft
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/fuzz.log")
  time_s=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$out/fuzz.log")
  last=$(grep -E '^#[0-9]+' "$out/fuzz.log" | tail -n 1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
  echo "fuzz: $t: $runs executions in ${time_s:-?} s, cov: $cov, ft: $ft, no crash" > "$out/report"
}

# As many targets at once as there are cores (each libFuzzer process is single-threaded), each
# named once (two jobs must not share a directory). Interrupted, the script stops its fuzzers.
mapfile -t targets < <(printf '%s\n' "${targets[@]}" | awk '!seen[$0]++')
for t in "${targets[@]}"; do rm -f "$sanitized_dir/fuzz/$t/failed" "$sanitized_dir/fuzz/$t/report"; done
trap 'kill $(jobs -p) 2> /dev/null || true' EXIT
echo "fuzz: ${#targets[@]} targets, $seconds s each, $jobs at a time"
for t in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  fuzz_target "$t" &
done
wait

failed=0
for t in "${targets[@]}"; do
  out="$sanitized_dir/fuzz/$t"
  if [ ! -e "$out/report" ]; then
    failed=1
    echo "fuzz: $t: FAILED: its run ended without a report (see $out/fuzz.log)" >&2
  elif [ -e "$out/failed" ]; then
    failed=1
    cat "$out/report" >&2
  else
    cat "$out/report"
  fi
done
exit "$failed"
