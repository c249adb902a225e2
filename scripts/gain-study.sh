#!/usr/bin/env bash
# Reproduces the tables of docs/paper.md "Gains": each row is one platoon-sim run of the
# paper scenario (7 followers, 90 s, 30 Hz) with the overrides shown, judged on the true states.
#   scripts/gain-study.sh [BUILD_DIR]        (default build/; run scripts/demo.sh or test.sh first)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sim="${1:-$root/build}/app/platoon-sim"
[ -x "$sim" ] || { echo "gain-study: $sim not built; run scripts/test.sh first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

field() { sed -n "s/^  \"$1\": \\([^,]*\\),*$/\\1/p" "$tmp/out/summary.json" | head -n 1; }
row() {  # row LABEL OVERRIDES...
  local label=$1; shift
  local args=()
  for o in "$@"; do args+=(--set "$o"); done
  "$sim" "$root/data/scenarios/paper.yaml" -o "$tmp/out" --force --no-plots -q "${args[@]}" > /dev/null 2>&1
  printf '| %-34s | %6s | %5s | %6s | %7.4f | %6.3f | %5.3f | %5.3f | %5s |\n' "$label" \
    "$(field funnel_violations)" "$(field collisions)" "$(field connectivity_breaks)" \
    "$(field steady_state_max_abs_e_d_m)" "$(field steady_state_max_abs_e_beta_deg)" \
    "$(field max_abs_v)" "$(field max_abs_omega)" "$(field nan_commands)"
}
header() {
  echo "| $1 | violations | collisions | breaks | ss max abs e_d [m] | ss max abs e_beta [deg] | max abs v [m/s] | max abs omega [rad/s] | NaN |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
}

echo "Gains (no sensor noise):"
header "k_d, k_beta"
row "shipped: 0.3, 0.0015"
row "paper: 0.005, 0.001" k_d=0.005 k_beta=0.001
for kd in 0.1 0.25 0.6 1.0; do row "k_d = $kd" k_d=$kd; done
for kb in 0.0005 0.005 0.01; do row "k_beta = $kb" k_beta=$kb; done
row "k_beta = 0.01, guard off" k_beta=0.01 bearing_step_limit=false

echo
echo "Paper gains at slower leaders:"
header "leader speed"
for v in 0.005 0.02 0.1; do
  sets=(k_d=0.005 k_beta=0.001)
  for i in 0 1 2 3 4 5; do sets+=("leader.segments.$i.v=$v"); done
  row "v_0 = $v m/s" "${sets[@]}"
  row "v_0 = $v m/s, start at d_des" "${sets[@]}" initial.d=0.75 initial.beta_deg=0 initial.gamma_deg=0
done

echo
echo "Measurement noise (sigma range, sigma bearing), sampled-data guard on and off:"
header "noise, guard"
for n in "0 0" "0.005 0.2" "0.01 0.3"; do
  set -- $n
  for guard in true false; do
    row "$1 m, $2 deg, guard $guard" sensor_noise.range_sigma_m=$1 sensor_noise.bearing_sigma_deg=$2 bearing_step_limit=$guard
  done
done
