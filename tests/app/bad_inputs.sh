# shellcheck shell=bash
# The bad-input catalogue: every entry is one ctest (app.bad_input.ID) run by bad_input_test.sh, and
# one row of the table in docs/testing.md "Bad inputs" (tests/app/bad_input_test.sh --table prints
# it; a test checks that the page holds exactly those rows).
#
# bad_input ID APP 'DESCRIPTION' 'EXPECTED MESSAGE' EXIT 'SETUP' ARGS...
#   ID           unique, [a-z0-9_]
#   DESCRIPTION  the bad input, as the table in docs/testing.md says it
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
bad_input camera_xml_u0_nan platoon-track 'camera: a ViSP XML u0 of nan (ViSP reads it as a number)' \
  "c.xml: camera 'camera-90deg': px, py, u0, v0, kud and kdu must be finite" 2 \
  'sed "s/<u0>[^<]*</<u0>nan</" "$data/sequences/apriltag/camera.xml" > c.xml' \
  -i "$data/sequences/apriltag/follower-1" --camera c.xml -o out -q
bad_input camera_xml_broken_distortion_model platoon-track 'camera: a ViSP XML whose distortion model has px 0 (an error, not a silent fallback to the plain model)' \
  "c.xml: camera 'camera-90deg': not a readable ViSP camera file: Camera parameter px = 0" 2 \
  'awk "/perspectiveProjWithDistortion/ {d = 1} d && /<px>/ {sub(/<px>320/, \"<px>0\")} {print}" "$data/sequences/apriltag/camera.xml" > c.xml' \
  -i "$data/sequences/apriltag/follower-1" --camera c.xml -o out -q
bad_input camera_xml_huge_image platoon-track 'camera: a ViSP XML image size of 10^8 px' \
  "c.xml: camera 'camera-90deg': image_width and image_height must be at most 32768" 2 \
  'sed "s/<image_width>640</<image_width>100000000</" "$data/sequences/apriltag/camera.xml" > c.xml' \
  -i "$data/sequences/apriltag/follower-1" --camera c.xml -o out -q

# --- CLI options ---
bad_input cli_sim_unknown_option platoon-sim 'an unknown option (one line, without the hint CLI11 adds)' \
  'platoon-sim: error: The following argument was not expected: --bogus' 2 '' \
  --bogus -o out -q
bad_input cli_sim_followers_zero platoon-sim '`--followers 0`' \
  '--followers: Value 0 not in range 1 to 1000' 2 '' \
  --followers 0 -o out -q
bad_input cli_sim_threads_zero platoon-sim '`--threads 0`' \
  '--threads: Value 0 not in range 1 to 256' 2 '' \
  --threads 0 --sensor image -o out -q
bad_input cli_sim_video_no_directory platoon-sim '`--video` in a directory that does not exist' \
  'nowhere: --video: directory does not exist' 2 '' \
  --video nowhere/run.mp4 --duration 1 -o out -q
bad_input cli_sim_video_fps_zero platoon-sim '`--video-fps 0`' \
  '--video-fps: must be in (0, 240]' 2 '' \
  --video run.mp4 --video-fps 0 --duration 1 -o out -q
bad_input cli_sim_video_unknown_follower platoon-sim '`--video-follower 9` with 7 followers' \
  '--video-follower: no follower 9 (1..7)' 2 '' \
  --video run.mp4 --video-follower 9 --duration 1 -o out -q
bad_input cli_sim_video_unknown_camera platoon-sim '`--video-cameras 1,8` with 7 followers' \
  '--video-cameras: no follower 8 (1..7)' 2 '' \
  --video run.mp4 --video-cameras 1,8 --sensor image --duration 1 -o out -q
bad_input cli_sim_video_cameras_ideal platoon-sim '`--video-cameras` with the ideal sensor (no camera frames)' \
  '--video-cameras: needs the image sensor (--sensor image)' 2 '' \
  --video run.mp4 --video-cameras 1 --duration 1 -o out -q
bad_input cli_sim_video_container platoon-sim '`--video run.mkv` (a container this build does not write)' \
  'run.mkv: --video: must end in' 2 '' \
  --video run.mkv --duration 1 -o out -q
bad_input cli_sim_video_option_alone platoon-sim '`--video-stills 3` without `--video`' \
  '--video-stills requires --video' 2 '' \
  --video-stills 3 --duration 1 -o out -q
bad_input cli_sim_duration_nan platoon-sim '`--duration nan` (an error, not a fallback to the scenario duration)' \
  "--duration: must be a finite number > 0 (got 'nan')" 2 '' \
  --duration nan -o out -q
bad_input cli_sim_seed_overflow platoon-sim '`--seed` beyond 63 bits (refused, not clamped)' \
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
bad_input cli_track_video_speed_zero platoon-track '`--video-speed 0`' \
  '--video-speed: must be in (0, 1000]' 2 '' \
  -i "$data/sequences/apriltag/follower-1" --camera "$data/sequences/apriltag/camera.xml" --video r.mp4 --video-speed 0 -o out -q
bad_input cli_track_video_is_directory platoon-track '`--video` naming a directory' \
  'out2.mp4: --video: is a directory' 2 'mkdir out2.mp4' \
  -i "$data/sequences/apriltag/follower-1" --camera "$data/sequences/apriltag/camera.xml" --video out2.mp4 -o out -q
bad_input cli_accuracy_noise_nan platoon-accuracy '`--noise nan`' \
  "--noise: must be a finite number >= 0 (got 'nan')" 2 '' \
  --noise nan
bad_input cli_calibrate_tag_id_negative platoon-calibrate '`--make-pattern apriltag --tag-id -1`' \
  '--tag-id: id -1 not in family 36h11 (0..586)' 2 '' \
  --make-pattern apriltag --tag-id -1 -o p.png -q
bad_input cli_track_fps_zero platoon-track '`--fps 0`' \
  "--fps: must be a finite number > 0 (got '0')" 2 '' \
  -i "$data/sequences/apriltag/follower-1" --camera "$data/sequences/apriltag/camera.xml" --fps 0 -o out -q
bad_input cli_track_fps_and_timestamps platoon-track '`--fps` together with `--timestamps`' \
  'excludes --timestamps' 2 'printf "frame,t\n1,0\n" > t.csv' \
  -i "$data/sequences/apriltag/follower-1" --camera "$data/sequences/apriltag/camera.xml" --fps 15 --timestamps t.csv -o out -q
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

# ===== Sections below: recorded footage, calibration views and outputs (timestamps, ground truth,
# image files, videos, patterns, calibration views, overwrites, the options of platoon-track,
# platoon-accuracy and platoon-calibrate). =====
tag="$data/sequences/apriltag"    # 120 JPEG frames image-000000.jpg ... of a 640x480 camera
track_in=(-i "$tag/follower-1/image-%06d.jpg" --camera "$tag/camera.xml" -o out -q)

# --- timestamps (platoon-track --timestamps) ---
bad_input timestamps_not_a_number platoon-track 'timestamps: a time that is not a number' \
  't.csv: line 2, t: not a number: '"'"'abc'"'"'' 2 'printf "frame,t\n0,abc\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_unit_suffix platoon-track 'timestamps: a time with a unit (`0.1s`)' \
  't.csv: line 3, t: not a number: '"'"'0.1s'"'"'' 2 'printf "frame,t\n0,0\n1,0.1s\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_nan platoon-track 'timestamps: a time of `nan`' \
  't.csv: line 2, t: not a number: '"'"'nan'"'"'' 2 'printf "frame,t\n0,nan\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_negative_frame platoon-track 'timestamps: a negative frame number' \
  't.csv: line 2, frame: not a non-negative integer: '"'"'-1'"'"'' 2 'printf "frame,t\n-1,0\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_fractional_frame platoon-track 'timestamps: a fractional frame number' \
  't.csv: line 3, frame: not a non-negative integer: '"'"'1.5'"'"'' 2 'printf "frame,t\n0,0\n1.5,0.1\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_duplicate_frame platoon-track 'timestamps: the same frame twice' \
  't.csv: line 4, frame: duplicate 1 (first on line 3)' 2 'printf "frame,t\n0,0\n1,0.1\n1,0.2\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_decreasing platoon-track 'timestamps: time going back' \
  't.csv: line 4, t: must increase with the frame: 0.05 s at frame 2 is not after 0.1 s at frame 1 (line 3)' 2 \
  'printf "frame,t\n0,0\n1,0.1\n2,0.05\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_repeated_time platoon-track 'timestamps: two frames at the same time' \
  't.csv: line 3, t: must increase with the frame: 0 s at frame 1 is not after 0 s at frame 0 (line 2)' 2 \
  'printf "frame,t\n0,0\n1,0\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_missing_frame platoon-track 'timestamps: a frame of the footage without a time' \
  't.csv: frame 2: no time for this frame (image-000002.jpg): the file needs a row for every frame' 2 \
  'printf "frame,t\n0,0\n1,0.1\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_missing_value platoon-track 'timestamps: a row without its time' \
  't.csv: line 2, t: missing value' 2 'printf "frame,t\n0\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_missing_column platoon-track 'timestamps: no `t` column' \
  't.csv: t: column missing from the header' 2 'printf "frame,time\n0,0\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_empty_file platoon-track 'timestamps: an empty file' \
  't.csv: empty file (a header row is needed)' 2 ': > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_no_rows platoon-track 'timestamps: a header and no rows' \
  't.csv: no rows (one frame,t row per frame is needed)' 2 'printf "frame,t\n" > t.csv' \
  "${track_in[@]}" --timestamps t.csv
bad_input timestamps_missing_file platoon-track 'timestamps: the file does not exist' \
  'none.csv: cannot open' 2 '' \
  "${track_in[@]}" --timestamps none.csv
bad_input timestamps_short_for_video platoon-track 'timestamps: fewer rows than the video has frames' \
  't.csv: frame 2: no time for this frame: the file needs a row for every frame' 2 \
  'printf "frame,t\n0,0\n1,0.1\n" > t.csv' \
  -i "$fixtures/video-640x480-4frames.avi" --camera "$tag/camera.xml" --timestamps t.csv -o out -q

# --- ground truth (platoon-track --ground-truth) ---
truth_header='frame,t,range_m,bearing_rad,visible'
bad_input truth_duplicate_frame platoon-track 'ground truth: the same frame twice' \
  'gt.csv: line 3, frame: duplicate 0 (first on line 2)' 2 \
  "printf '$truth_header\n0,0,1,0,1\n0,0.1,1,0,1\n' > gt.csv" \
  "${track_in[@]}" --ground-truth gt.csv
bad_input truth_negative_frame platoon-track 'ground truth: a negative frame number' \
  'gt.csv: line 2, frame: not a non-negative integer: '"'"'-3'"'"'' 2 \
  "printf '$truth_header\n-3,0,1,0,1\n' > gt.csv" \
  "${track_in[@]}" --ground-truth gt.csv
bad_input truth_range_not_positive platoon-track 'ground truth: a range <= 0' \
  'gt.csv: line 2, range_m: must be > 0 (got -1)' 2 \
  "printf '$truth_header\n0,0,-1,0,1\n' > gt.csv" \
  "${track_in[@]}" --ground-truth gt.csv
bad_input truth_range_unit_suffix platoon-track 'ground truth: a range with a unit (`1.2m`)' \
  'gt.csv: line 2, range_m: not a number: '"'"'1.2m'"'"'' 2 \
  "printf '$truth_header\n0,0,1.2m,0,1\n' > gt.csv" \
  "${track_in[@]}" --ground-truth gt.csv
bad_input truth_bearing_in_degrees platoon-track 'ground truth: a bearing outside [-pi, pi] (degrees?)' \
  'gt.csv: line 2, bearing_rad: must be in [-pi, pi] (got 12.5)' 2 \
  "printf '$truth_header\n0,0,1,12.5,1\n' > gt.csv" \
  "${track_in[@]}" --ground-truth gt.csv
bad_input truth_visible_not_boolean platoon-track 'ground truth: `visible` neither 0 nor 1' \
  'gt.csv: line 2, visible: must be 0 or 1 (got '"'"'yes'"'"')' 2 \
  "printf '$truth_header\n0,0,1,0,yes\n' > gt.csv" \
  "${track_in[@]}" --ground-truth gt.csv
bad_input truth_no_rows platoon-track 'ground truth: a header and no rows' \
  'gt.csv: no rows (one frame,range_m,bearing_rad row per frame)' 2 \
  "printf '$truth_header\n' > gt.csv" \
  "${track_in[@]}" --ground-truth gt.csv
bad_input truth_missing_column platoon-track 'ground truth: no `bearing_rad` column' \
  'gt.csv: bearing_rad: column missing from the header' 2 \
  'printf "frame,range_m\n0,1\n" > gt.csv' \
  "${track_in[@]}" --ground-truth gt.csv

# --- image files (platoon-track): one bad frame in a run is logged and skipped, with its status in
# track.csv; a first frame that does not fit the camera, or footage where nothing decodes, is an error ---
bad_input image_zero_bytes platoon-track 'image files: every frame an empty file' \
  'in: no frame decodes (2 files, the first image-0000.png: cannot decode the file (empty, truncated or not an image))' 2 \
  'mkdir in && : > in/image-0000.png && : > in/image-0001.png' \
  -i in --camera "$tag/camera.xml" -o out -q
bad_input image_truncated_png platoon-track 'image files: a truncated PNG, the only frame' \
  'in: no frame decodes (1 files, the first image-0000.png: cannot decode the file' 2 \
  'mkdir in && head -c 3000 "$data/../calib/apriltag-36h11-id0-160mm.png" > in/image-0000.png' \
  -i in --camera "$tag/camera.xml" -o out -q
bad_input image_not_an_image platoon-track 'image files: a text file named `.jpg`' \
  'in: no frame decodes (1 files, the first frame.jpg: cannot decode the file' 2 \
  'mkdir in && echo "not a picture" > in/frame.jpg' \
  -i in --camera "$tag/camera.xml" -o out -q
bad_input image_wrong_size platoon-track 'image files: the first frame not of the camera'"'"'s size' \
  'in/frame.pgm: first frame: 320x240 but the camera is 640x480 (every frame must fit the camera)' 2 \
  'mkdir in && { printf "P5\n320 240\n255\n"; head -c 76800 /dev/zero; } > in/frame.pgm' \
  -i in --camera "$tag/camera.xml" -o out -q
bad_input image_16bit_png platoon-track 'image files: a 16-bit PNG first' \
  'in/grey16-gradient-640x480.png: first frame: more than 8 bits per sample, frames must be 8-bit' 2 \
  'mkdir in && cp "$fixtures/grey16-gradient-640x480.png" in/' \
  -i in --camera "$tag/camera.xml" -o out -q
bad_input image_wrong_depth_pgm platoon-track 'image files: a PGM with 16-bit samples (maxval 65535) first' \
  'in/frame.pgm: first frame: more than 8 bits per sample, frames must be 8-bit' 2 \
  'mkdir in && { printf "P5\n640 480\n65535\n"; head -c 614400 /dev/zero; } > in/frame.pgm' \
  -i in --camera "$tag/camera.xml" -o out -q
bad_input image_wrong_size_after_first_unreadable platoon-track 'image files: an empty first file, then a frame of another size' \
  'in/image-0001.pgm: first frame: 64x48 but the camera is 640x480' 2 \
  'mkdir in && : > in/image-0000.pgm && { printf "P5\n64 48\n255\n"; head -c 3072 /dev/zero; } > in/image-0001.pgm' \
  -i 'in/image-%04d.pgm' --camera "$tag/camera.xml" -o out -q

# --- videos (platoon-track -i VIDEO) ---
bad_input video_not_a_video platoon-track 'video: a file that is no video' \
  'clip.avi: cannot open as a video (and it is no pattern or directory)' 2 'echo "not a video" > clip.avi' \
  -i clip.avi --camera "$tag/camera.xml" -o out -q
bad_input video_truncated platoon-track 'video: the first 300 bytes of a video' \
  'clip.avi: cannot open as a video' 2 'head -c 300 "$fixtures/video-640x480-4frames.avi" > clip.avi' \
  -i clip.avi --camera "$tag/camera.xml" -o out -q
bad_input video_wrong_size platoon-track 'video: frames not of the camera'"'"'s size' \
  'video-64x48-2frames.avi: first frame: 64x48 but the camera is 640x480' 2 '' \
  -i "$fixtures/video-64x48-2frames.avi" --camera "$tag/camera.xml" -o out -q

# --- patterns and directories (platoon-track -i) ---
bad_input pattern_no_match platoon-track 'pattern: no file matches' \
  'none-%04d.png: no file matches the pattern' 2 '' \
  -i none-%04d.png --camera "$tag/camera.xml" -o out -q
bad_input pattern_stray_file platoon-track 'pattern: a stray `image-99999999.png` next to `image-0001.png`' \
  'in/image-99999999.png: frame index 99999999 is 99999998 after the previous file'"'"'s (image-0001.png); a pattern allows a step of at most 1000' 2 \
  'mkdir in && cp "$tag/follower-1/image-000000.jpg" in/image-0001.png && cp in/image-0001.png in/image-99999999.png' \
  -i 'in/image-%d.png' --camera "$tag/camera.xml" -o out -q
bad_input pattern_index_too_long platoon-track 'pattern: an index of 30 digits' \
  'in/image-123456789012345678901234567890.png: frame index has 30 digits, at most 9 are read' 2 \
  'mkdir in && cp "$tag/follower-1/image-000000.jpg" in/image-123456789012345678901234567890.png' \
  -i 'in/image-%d.png' --camera "$tag/camera.xml" -o out -q
bad_input pattern_two_conversions platoon-track 'pattern: two `%d` in the name' \
  'in/%d-%d.png: a pattern needs exactly one %d or %0Nd in the file name (and no other %)' 2 'mkdir in' \
  -i 'in/%d-%d.png' --camera "$tag/camera.xml" -o out -q
bad_input input_directory_without_images platoon-track 'input: a directory holding no image files' \
  'in: directory holds no image files (png, jpg, pgm, ppm, bmp)' 2 'mkdir in && echo x > in/notes.txt' \
  -i in --camera "$tag/camera.xml" -o out -q
bad_input input_missing platoon-track 'input: no such file or directory' \
  'nowhere: no such file, directory or pattern' 2 '' \
  -i nowhere --camera "$tag/camera.xml" -o out -q

# --- the options of platoon-track ---
bad_input track_range_zero platoon-track '`--range 0`' \
  '--range: must be a finite number > 0 [m] (got 0)' 2 '' \
  "${track_in[@]}" --range 0
bad_input track_range_negative platoon-track '`--range -1`' \
  '--range: must be a finite number > 0 [m] (got -1)' 2 '' \
  "${track_in[@]}" --range -1
bad_input track_tag_family_unknown platoon-track '`--tag-family` that does not exist' \
  '--tag-family: unknown AprilTag family '"'"'99h1'"'"'' 2 '' \
  "${track_in[@]}" --tag-family 99h1
bad_input track_controller_missing platoon-track '`--controller` scenario that does not exist' \
  'none.yaml: cannot open scenario file' 2 '' \
  "${track_in[@]}" --controller none.yaml
bad_input track_camera_name_not_found platoon-track 'camera: `--camera-name` not in the file' \
  "$tag/camera.xml: camera 'front': not found" 2 '' \
  "${track_in[@]}" --camera-name front
bad_input track_camera_one_other_name platoon-track 'camera: `--camera-name` not the file'"'"'s only camera' \
  "one.xml: camera 'front': not found; the file holds 'Camera'" 2 \
  'sed "s|<name>camera-90deg</name>|<name>Camera</name>|" "$data/sequences/apriltag/camera.xml" > one.xml' \
  -i "$tag/follower-1" --camera one.xml --camera-name front -o out -q
bad_input track_camera_two_unnamed platoon-track 'camera: two cameras in the file and no `--camera-name`' \
  "two.xml: camera: 2 cameras in the file ('left', 'right')" 2 \
  'c="$data/sequences/apriltag/camera.xml"; { sed -n "1,/<\/camera>/p" "$c" | sed "s|<name>camera-90deg</name>|<name>left</name>|"; sed -n "/<camera>/,/<\/camera>/p" "$c" | sed "s|<name>camera-90deg</name>|<name>right</name>|"; echo "</root>"; } > two.xml' \
  -i "$tag/follower-1" --camera two.xml -o out -q
bad_input track_camera_yaml_incomplete platoon-track 'camera: an OpenCV YAML without `image_height`' \
  'cam.yml: image_height: missing' 2 'printf "%%YAML:1.0\nimage_width: 640\n" > cam.yml' \
  -i "$tag/follower-1" --camera cam.yml -o out -q

# --- outputs: checked before anything is written, never overwritten without --force ---
bad_input track_output_exists platoon-track 'output: a results directory that is not empty' \
  'out: output directory is not empty (use --force to replace its results)' 2 'mkdir out && echo x > out/track.csv' \
  "${track_in[@]}"
bad_input track_output_is_a_file platoon-track 'output: `-o` names a file' \
  'out: exists and is not a directory' 2 'echo x > out' \
  "${track_in[@]}" --force
bad_input sim_output_is_a_file platoon-sim 'output: `-o` names a file' \
  'out: exists and is not a directory' 2 'echo x > out' \
  -o out --force --duration 0.1 -q
bad_input sim_record_not_a_recording platoon-sim 'output: `--record --force` into a directory holding other files' \
  'rec/notes.txt: not part of a recording: --force replaces a recording only in a directory that holds nothing else' 2 \
  'mkdir rec && echo x > rec/notes.txt' \
  --sensor image --record rec --force --duration 0.1 -o out -q
bad_input sim_record_exists platoon-sim 'output: `--record` into a directory that is not empty' \
  'rec: output directory is not empty' 2 'mkdir rec && echo x > rec/camera.xml' \
  --sensor image --record rec --duration 0.1 -o out -q
bad_input sim_record_needs_image_sensor platoon-sim 'output: `--record` with the ideal sensor' \
  '--record: needs the image sensor (--sensor image)' 2 '' \
  --sensor ideal --record rec --duration 0.1 -o out -q
bad_input calib_output_exists platoon-calibrate 'output: the camera XML exists' \
  'camera.xml: exists (use --force to replace it)' 2 'mkdir in && echo x > camera.xml && cp "$fixtures/grey16-gradient-640x480.png" in/' \
  -i in --square 0.03 -o camera.xml -q
bad_input calib_report_exists platoon-calibrate 'output: `calibration-report.json` exists next to a new camera XML' \
  'calibration-report.json: exists (use --force to replace it)' 2 \
  'mkdir in cal && echo "{}" > cal/calibration-report.json && cp "$fixtures/grey16-gradient-640x480.png" in/' \
  -i in --square 0.03 -o cal/camera.xml -q
bad_input calib_yaml_is_the_xml platoon-calibrate 'output: `--yaml` names the camera XML' \
  'cam.xml: named for two outputs, the camera XML (-o) and the OpenCV YAML (--yaml)' 2 'mkdir in' \
  -i in --square 0.03 -o cam.xml --yaml cam.xml -q
bad_input calib_output_dir_missing platoon-calibrate 'output: the camera XML'"'"'s directory does not exist' \
  'no/such: directory does not exist' 2 'mkdir in' \
  -i in --square 0.03 -o no/such/camera.xml -q
bad_input calib_output_unwritable platoon-calibrate 'output: a camera XML where nothing can be written' \
  '/proc/nope: directory does not exist' 2 'mkdir in' \
  -i in --square 0.03 -o /proc/nope/camera.xml -q
bad_input accuracy_per_frame_unwritable platoon-accuracy 'output: `--per-frame` in a directory that does not exist' \
  'no/such: directory does not exist' 2 '' \
  --dataset "$data/validation/povray/sphere" --per-frame no/such/f.csv
bad_input accuracy_per_frame_exists platoon-accuracy 'output: `--per-frame` names an existing file' \
  'f.csv: exists (platoon-accuracy does not replace it: remove it or name another)' 2 'echo x > f.csv' \
  --dataset "$data/validation/povray/sphere" --per-frame f.csv

# --- calibration views (platoon-calibrate -i) ---
bad_input views_empty_directory platoon-calibrate 'views: an empty directory' \
  'in: directory holds no image files' 2 'mkdir in' \
  -i in --square 0.03 -o camera.xml -q
bad_input views_without_the_target platoon-calibrate 'views: images without the board' \
  'in: the chessboard 9x6 was found in none of 3 images' 2 \
  'mkdir in && for k in 1 2 3; do { printf "P5\n64 48\n255\n"; head -c 3072 /dev/zero; } > in/v$k.pgm; done' \
  -i in --square 0.03 -o camera.xml -q
bad_input views_mixed_sizes platoon-calibrate 'views: images of two sizes' \
  'in/v2.pgm: image is 32x24 but the first was 64x48: one camera, one size' 2 \
  'mkdir in && { printf "P5\n64 48\n255\n"; head -c 3072 /dev/zero; } > in/v1.pgm && { printf "P5\n32 24\n255\n"; head -c 768 /dev/zero; } > in/v2.pgm' \
  -i in --square 0.03 -o camera.xml -q
bad_input views_all_unreadable platoon-calibrate 'views: every file empty or truncated' \
  'in: no readable images (2 files, the first a.png: cannot decode the file' 2 \
  'mkdir in && : > in/a.png && head -c 3000 "$data/../calib/apriltag-36h11-id0-160mm.png" > in/b.png' \
  -i in --square 0.03 -o camera.xml -q
bad_input views_16bit platoon-calibrate 'views: a 16-bit PNG, the only view' \
  'in: no readable images (1 files, the first grey16-gradient-640x480.png: more than 8 bits per sample, frames must be 8-bit)' 2 \
  'mkdir in && cp "$fixtures/grey16-gradient-640x480.png" in/' \
  -i in --square 0.03 -o camera.xml -q
bad_input views_too_few platoon-calibrate 'views: the board in fewer views than needed' \
  'in: only 3 usable views; at least 5 are needed' 2 \
  '"$bin/platoon-calibrate" --make-views all --board 9x6 --square 0.03 -q && mkdir in && cp all/view-0[012].png in/ && rm -r all' \
  -i in --board 9x6 --square 0.03 -o camera.xml -q
bad_input views_wrong_board platoon-calibrate 'views: `--board` that is not the one in the views' \
  'views: the chessboard 7x7 was found in none of 15 images' 2 \
  '"$bin/platoon-calibrate" --make-views views --board 9x6 --square 0.03 -q' \
  -i views --board 7x7 --square 0.03 -o camera.xml -q
bad_input calib_square_zero platoon-calibrate '`--square 0`' \
  '--square: must be > 0' 2 'mkdir in' \
  -i in --square 0 -o camera.xml -q
bad_input calib_square_negative platoon-calibrate '`--square -0.03`' \
  '--square: must be > 0' 2 'mkdir in' \
  -i in --square -0.03 -o camera.xml -q

# --- labelled datasets (platoon-accuracy --dataset) ---
acc_header='file,marker,range_m,bearing_rad,camera_forward_m,camera_height_m,marker_forward_m,marker_height_m,sphere_radius_m,tag_family,tag_size_m,tag_id,marker_yaw_rad,fully_in_view'
acc_set='mkdir set && cp "$data/validation/povray/sphere/camera.xml" set/'
bad_input accuracy_dataset_missing platoon-accuracy 'dataset: the directory does not exist' \
  'nowhere/camera.xml: cannot open camera file' 2 '' \
  --dataset nowhere
bad_input accuracy_camera_name_unknown platoon-accuracy 'dataset: `--camera-name` not in its camera.xml' \
  "camera 'nope': not found" 2 '' \
  --dataset "$data/validation/povray/sphere" --camera-name nope
bad_input accuracy_image_missing platoon-accuracy 'dataset: an image it lists does not exist' \
  'set/frame_9999.png: cannot read the image' 2 \
  "$acc_set && printf '$acc_header\nframe_9999.png,sphere,1,0,0.12,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n' > set/ground_truth.csv" \
  --dataset set
bad_input accuracy_image_16bit platoon-accuracy 'dataset: a 16-bit PNG' \
  'set/g.png: more than 8 bits per sample, frames must be 8-bit' 2 \
  "$acc_set && cp \"\$fixtures/grey16-gradient-640x480.png\" set/g.png && printf '$acc_header\ng.png,sphere,1,0,0.12,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n' > set/ground_truth.csv" \
  --dataset set
bad_input accuracy_image_wrong_size platoon-accuracy 'dataset: an image not of the camera'"'"'s size' \
  'set/s.pgm: image is 64x48, the camera 640x480' 2 \
  "$acc_set && { printf 'P5\n64 48\n255\n'; head -c 3072 /dev/zero; } > set/s.pgm && printf '$acc_header\ns.pgm,sphere,1,0,0.12,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n' > set/ground_truth.csv" \
  --dataset set
bad_input accuracy_truth_unknown_marker platoon-accuracy 'dataset: a marker that is neither sphere nor apriltag' \
  "set/ground_truth.csv: line 2, marker: unknown marker 'cube' (sphere, apriltag)" 2 \
  "$acc_set && printf '$acc_header\nf.png,cube,1,0,0.12,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n' > set/ground_truth.csv" \
  --dataset set
bad_input accuracy_truth_range_not_positive platoon-accuracy 'dataset: a true range <= 0' \
  'set/ground_truth.csv: line 2, range_m: must be > 0 (got 0)' 2 \
  "$acc_set && printf '$acc_header\nf.png,sphere,0,0,0.12,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n' > set/ground_truth.csv" \
  --dataset set

# --- rosbag footage (platoon-track -i run.bag, platoon-sim --record-bag; ROS builds only, ids bag_*) ---
# A 0.1 s recording of one follower: /robot1/camera/image_raw, camera_info, ground_truth, cmd_vel.
make_bag='"$bin/platoon-sim" --sensor image --followers 1 --duration 0.1 --no-plots --record-bag run.bag -o sim -q > /dev/null'
bad_input bag_does_not_open platoon-track 'rosbag: a `.bag` file that is not a bag' \
  'run.bag: cannot open as a rosbag' 2 'echo "not a bag" > run.bag' \
  -i run.bag --topic /robot1/camera/image_raw -o out -q
bad_input bag_no_topic platoon-track 'rosbag: a `.bag` input without `--topic`' \
  'run.bag: --topic: is required for a rosbag input (its image topics: /robot1/camera/image_raw)' 2 "$make_bag" \
  -i run.bag -o out -q
bad_input bag_topic_absent platoon-track 'rosbag: a `--topic` that is not in the bag' \
  "run.bag: --topic: '/robot2/camera/image_raw' is not in the bag; its image topics: /robot1/camera/image_raw" 2 "$make_bag" \
  -i run.bag --topic /robot2/camera/image_raw -o out -q
bad_input bag_topic_not_image platoon-track 'rosbag: a `--topic` that is not a sensor_msgs/Image' \
  "run.bag: --topic: '/robot1/cmd_vel' is a geometry_msgs/Twist, not a sensor_msgs/Image" 2 "$make_bag" \
  -i run.bag --topic /robot1/cmd_vel -o out -q
bad_input bag_with_fps platoon-track 'rosbag: `--fps` with a bag (its frames carry their stamps)' \
  'run.bag: --fps: the frames carry their own stamps (bag)' 2 "$make_bag" \
  -i run.bag --topic /robot1/camera/image_raw --fps 30 -o out -q
bad_input bag_with_timestamps platoon-track 'rosbag: `--timestamps` with a bag' \
  'run.bag: --timestamps: the frames carry their own stamps (bag)' 2 "$make_bag && printf 'frame,t\n0,0\n' > t.csv" \
  -i run.bag --topic /robot1/camera/image_raw --timestamps t.csv -o out -q
bad_input cli_track_topic_without_bag platoon-track '`--topic` with an input that is not a bag' \
  '--topic: is only for a rosbag input (.bag)' 2 '' \
  -i "$tag/follower-1/image-%06d.jpg" --camera "$tag/camera.xml" --topic /robot1/camera/image_raw -o out -q
bad_input bag_record_exists platoon-sim 'output: `--record-bag` onto a file that exists' \
  'run.bag: --record-bag: exists (use --force to replace it)' 2 'echo x > run.bag' \
  --sensor image --record-bag run.bag --duration 0.1 -o out -q
bad_input bag_record_needs_image_sensor platoon-sim 'output: `--record-bag` with the ideal sensor' \
  '--record-bag: needs the image sensor (--sensor image)' 2 '' \
  --sensor ideal --record-bag run.bag --duration 0.1 -o out -q
