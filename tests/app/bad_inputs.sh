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
bad_input scenario_list_as_key platoon-sim 'scenario: a list used as a key' \
  's.yaml: line 1: a key must be a plain name, not a list or a map' 2 \
  '{ echo "[a, b]: 1"; cat "$data/scenarios/paper.yaml"; } > s.yaml' \
  s.yaml -o out -q
bad_input scenario_flag_capitalised platoon-sim 'scenario: a flag spelt `True`' \
  's.yaml: camera.distortion: expected true or false' 2 \
  'sed "s/^camera: {/camera: {distortion: True, /" "$data/scenarios/paper.yaml" > s.yaml' \
  s.yaml -o out -q
bad_input scenario_flag_yes platoon-sim 'scenario: a flag spelt `yes`' \
  's.yaml: bearing_step_limit: expected true or false' 2 \
  'sed "s/^bearing_step_limit: true/bearing_step_limit: yes/" "$data/scenarios/paper.yaml" > s.yaml' \
  s.yaml -o out -q
bad_input scenario_integer_overflow platoon-sim 'scenario: a whole number beyond 32 bits (`substeps: 4294967297`)' \
  's.yaml: leader.substeps: must be in 1..1000' 2 \
  'sed "s/^  substeps: 10/  substeps: 4294967297/" "$data/scenarios/paper.yaml" > s.yaml' \
  s.yaml -o out -q
bad_input scenario_number_trailing_text platoon-sim 'scenario: a number with trailing text (`0.3x`)' \
  's.yaml: k_d: expected a number' 2 \
  'sed "s/^k_d: 0.3 /k_d: 0.3x/" "$data/scenarios/paper.yaml" > s.yaml' \
  s.yaml -o out -q
bad_input scenario_key_without_value platoon-sim 'scenario: a key with no value' \
  's.yaml: k_d: has no value' 2 \
  'sed "s/^k_d: 0.3 .*/k_d:/" "$data/scenarios/paper.yaml" > s.yaml' \
  s.yaml -o out -q
bad_input scenario_name_two_lines platoon-sim 'scenario: a name with a newline (it goes into gnuplot titles)' \
  's.yaml: name: must be one line without control characters' 2 \
  'sed "s/^name: paper/name: \"two\\\\nlines\"/" "$data/scenarios/paper.yaml" > s.yaml' \
  s.yaml -o out -q
bad_input scenario_tag_family_too_small platoon-sim 'scenario: a 16h5 tag family (30 codes) for 31 followers' \
  's.yaml: marker.tag_family: 16h5 has 30 codes, too few for 31 followers' 2 \
  'sed "s/tag_family: 36h11/tag_family: 16h5/" "$data/scenarios/paper.yaml" > s.yaml' \
  s.yaml --followers 31 --set initial.d=0.75 --set initial.beta_deg=0 --set initial.gamma_deg=0 \
  --sensor image --marker apriltag -o out -q

# --- --set ---
bad_input set_not_a_number platoon-sim '`--set` with a value that is not a number' \
  'k_beta: expected a number' 2 '' \
  --set k_beta=oops -o out -q
bad_input set_key_inside_value platoon-sim '`--set` of a key inside a plain value (`k_d.x=1`)' \
  'paper.yaml: k_d.x: k_d is a value, not a map or a list' 2 '' \
  --set k_d.x=1 -o out -q
bad_input set_integer_overflow platoon-sim '`--set` of a whole number beyond 32 bits' \
  'paper.yaml: leader.substeps: must be in 1..1000' 2 '' \
  --set leader.substeps=4294967297 -o out -q
bad_input set_flag_misspelt platoon-sim '`--set` of a flag spelt `ture`' \
  'paper.yaml: render.bodies.enabled: expected true or false' 2 '' \
  --set render.bodies.enabled=ture -o out -q
bad_input set_bad_list_index platoon-sim '`--set` with a list index that is not a number' \
  "paper.yaml: leader.segments.x.v: 'x' is not a list index" 2 '' \
  --set leader.segments.x.v=0.2 -o out -q
bad_input set_empty_value platoon-sim '`--set` with no value (`k_d=`)' \
  'paper.yaml: k_d: has no value' 2 '' \
  --set k_d= -o out -q
bad_input set_negative_seed platoon-sim '`--set` of a negative seed' \
  'paper.yaml: seed: must be in 0..9223372036854775807' 2 '' \
  --set seed=-1 -o out -q

# --- camera files (platoon-track) ---
bad_input camera_missing platoon-track 'camera: the file does not exist' \
  'missing.xml: cannot open camera file' 2 '' \
  -i "$data/sequences/apriltag/follower-1" --camera missing.xml -o out -q
bad_input camera_yaml_short_matrix platoon-track 'camera: an OpenCV YAML matrix with fewer numbers than rows x cols' \
  'c.yml: camera_matrix: malformed matrix' 2 \
  'printf "%%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1., 2. ]\ndistortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n   data: [ 0., 0., 0., 0., 0. ]\n" > c.yml' \
  -i "$data/sequences/apriltag/follower-1" --camera c.yml -o out -q
bad_input camera_yaml_width_not_a_number platoon-track 'camera: an OpenCV YAML image_width that is not a number' \
  'c.yml: image_width: expected a whole number' 2 \
  'printf "%%YAML:1.0\n---\nimage_width: wide\nimage_height: 480\n" > c.yml' \
  -i "$data/sequences/apriltag/follower-1" --camera c.yml -o out -q
bad_input camera_yaml_no_header platoon-track 'camera: an OpenCV YAML without its `%YAML:1.0` header' \
  'c.yml: not an OpenCV calibration file' 2 \
  'printf "image_width: 640\nimage_height: 480\n" > c.yml' \
  -i "$data/sequences/apriltag/follower-1" --camera c.yml -o out -q
bad_input camera_xml_px_not_a_number platoon-track 'camera: a ViSP XML px that is not a number' \
  "c.xml: camera 'camera-90deg': not a readable ViSP camera file" 2 \
  'sed "s/<px>320</<px>wide</" "$data/sequences/apriltag/camera.xml" > c.xml' \
  -i "$data/sequences/apriltag/follower-1" --camera c.xml -o out -q
bad_input camera_xml_broken_distortion_model platoon-track 'camera: a ViSP XML whose distortion model has px 0 (the plain model was used instead)' \
  "c.xml: camera 'camera-90deg': not a readable ViSP camera file: Camera parameter px = 0" 2 \
  'awk "/perspectiveProjWithDistortion/ {d = 1} d && /<px>/ {sub(/<px>320/, \"<px>0\")} {print}" "$data/sequences/apriltag/camera.xml" > c.xml' \
  -i "$data/sequences/apriltag/follower-1" --camera c.xml -o out -q
bad_input camera_xml_huge_image platoon-track 'camera: a ViSP XML image size of 10^8 px' \
  "c.xml: camera 'camera-90deg': image_width and image_height must be at most 32768" 2 \
  'sed "s/<image_width>640</<image_width>100000000</" "$data/sequences/apriltag/camera.xml" > c.xml' \
  -i "$data/sequences/apriltag/follower-1" --camera c.xml -o out -q

# --- CLI options ---
bad_input cli_sim_unknown_option platoon-sim 'an unknown option (CLI11 used to add a second line)' \
  'platoon-sim: error: The following argument was not expected: --bogus' 2 '' \
  --bogus -o out -q
bad_input cli_sim_followers_zero platoon-sim '`--followers 0`' \
  '--followers: Value 0 not in range 1 to 1000' 2 '' \
  --followers 0 -o out -q
bad_input cli_sim_duration_nan platoon-sim '`--duration nan` (CLI11 let it through, and the scenario duration was used)' \
  "--duration: must be a finite number > 0 (got 'nan')" 2 '' \
  --duration nan -o out -q
bad_input cli_sim_seed_overflow platoon-sim '`--seed` beyond 63 bits (CLI11 clamped it)' \
  'paper.yaml: seed: must be in 0..9223372036854775807' 2 '' \
  --seed 99999999999999999999 -o out -q
bad_input cli_track_tag_id_outside_family platoon-track '`--tag-id 587` with the 36h11 family (ids 0..586)' \
  '--tag-id: family 36h11 has ids 0..586 (got 587)' 2 '' \
  -i "$data/sequences/apriltag/follower-1" --camera "$data/sequences/apriltag/camera.xml" --tag-id 587 -o out -q
bad_input cli_track_bad_response platoon-track '`--response` that is no camera response' \
  "--response: 'bright' is not a camera response" 2 '' \
  -i "$data/sequences/apriltag/follower-1" --camera "$data/sequences/apriltag/camera.xml" --response bright -o out -q
bad_input cli_track_mount_nan platoon-track '`--camera-height nan`' \
  "--camera-height: must be a finite number (got 'nan')" 2 '' \
  -i "$data/sequences/apriltag/follower-1" --camera "$data/sequences/apriltag/camera.xml" --camera-height nan -o out -q
bad_input cli_accuracy_noise_nan platoon-accuracy '`--noise nan`' \
  "--noise: must be a finite number >= 0 (got 'nan')" 2 '' \
  --noise nan
bad_input cli_calibrate_tag_id_negative platoon-calibrate '`--make-pattern apriltag --tag-id -1`' \
  '--tag-id: id -1 not in family 36h11 (0..586)' 2 '' \
  --make-pattern apriltag --tag-id -1 -o p.png -q
bad_input cli_track_no_input platoon-track 'no `-i` input' \
  'platoon-track: error: --input is required' 2 '' \
  --camera "$data/sequences/apriltag/camera.xml" -o out -q
bad_input cli_accuracy_frames_zero platoon-accuracy '`--frames 0`' \
  '--frames: Value 0 not in range 1 to 100' 2 '' \
  --frames 0
bad_input cli_calibrate_negative_board platoon-calibrate '`--make-pattern` with `--board -5x6` (a negative cv::Mat)' \
  '--board: needs 2..200 points a side (got -5x6)' 2 '' \
  --make-pattern chessboard --board -5x6 -o p.png -q
bad_input cli_calibrate_board_syntax platoon-calibrate '`--board 9x`' \
  "--board: expected WxH, e.g. 9x6 (got '9x')" 2 '' \
  --make-pattern chessboard --board 9x -o p.png -q
bad_input cli_calibrate_huge_pattern platoon-calibrate '`--make-pattern` of 1 m squares at 2400 dpi' \
  '--square: the pattern would be wider than 30000 px' 2 '' \
  --make-pattern chessboard --square 1 --dpi 2400 -o p.png -q
bad_input cli_calibrate_views_bad_board platoon-calibrate '`--make-views` with `--board 5x-6`' \
  '--board: needs 2..200 points a side (got 5x-6)' 2 '' \
  --make-views views --board 5x-6 -q
