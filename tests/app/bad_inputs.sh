# shellcheck shell=bash
# The bad-input catalogue: every entry is one ctest (app.bad_input.ID) run by bad_input_test.sh, and
# one row of the README's table (tests/app/bad_input_test.sh --table prints it; a test checks the
# README holds exactly those rows).
#
# bad_input ID APP 'DESCRIPTION' 'EXPECTED MESSAGE' EXIT 'SETUP' ARGS...
#   ID           unique, [a-z0-9_]
#   DESCRIPTION  the bad input, as the README table says it
#   EXPECTED     a fixed substring of the one line on stderr (name the file and the field)
#   EXIT         the exit code (2 for usage and input errors)
#   SETUP        shell run first in the fresh working directory (files made there are not "left behind")
#   ARGS         the app's arguments; write outputs to relative paths (`-o out`)
# Single quotes keep $data and $fixtures for the runner to expand.

# --- scenario YAML (platoon-sim) ---
bad_input scenario_negative_gain platoon-sim 'scenario: a negative gain' \
  's.yaml: k_d: must be > 0' 2 \
  'sed "s/^k_d: .*/k_d: -0.3/" "$data/scenarios/paper.yaml" > s.yaml' \
  s.yaml -o out -q
bad_input scenario_unknown_key platoon-sim 'scenario: an unknown key' \
  's.yaml: kd: unknown key' 2 \
  'sed "s/^k_d: .*/kd: 0.3/" "$data/scenarios/paper.yaml" > s.yaml' \
  s.yaml -o out -q
bad_input scenario_missing_file platoon-sim 'scenario: the file does not exist' \
  'missing.yaml: cannot open scenario file' 2 '' \
  missing.yaml -o out -q

# --- --set ---
bad_input set_not_a_number platoon-sim '`--set` with a value that is not a number' \
  'k_beta: expected a number' 2 '' \
  --set k_beta=oops -o out -q

# --- camera files (platoon-track) ---
bad_input camera_missing platoon-track 'camera: the file does not exist' \
  'missing.xml: cannot open camera file' 2 '' \
  -i "$data/sequences/apriltag/follower-1" --camera missing.xml -o out -q
