# The simulation study of Verginis, Bechlioulis, Dimarogonas, Kyriakopoulos, "Decentralized 2-D
# Control of Vehicular Platoons under Limited Visual Feedback", IROS 2015, Section IV.
# SI units unless a key says otherwise (_deg). Every key is listed; see README "Scenario files".
name: paper
followers: 7                # N
duration_s: 90              # simulated time [s]
control_rate_hz: 30         # camera and control rate [Hz]
seed: 1
sensor: ideal               # ideal: exact d and beta, "not visible" outside camera range and AoV
                            # image: render each camera's frame, track the marker (--sensor image)
sensor_noise: {range_sigma_m: 0, bearing_sigma_deg: 0}   # ideal sensor only

# Camera: D = 2 m, AoV = 90 deg (640 x 480, px = py = 320). Instead of aov_deg, a ViSP camera file:
#   camera: {range_m: 2.0, file: ../../calib/camera-90deg.xml, name: camera-90deg, distortion: false}
# (relative paths are relative to this file). forward_m / height_m: camera on the follower.
camera: {range_m: 2.0, aov_deg: 90, forward_m: 0, height_m: 0}

# Marker on every vehicle (image sensor). sphere: radius on a mast height_m above the reference
# point; apriltag: plate on the rear (forward_m < 0), tag_size_m = black-square edge, vehicle k
# carries id k. With the default mounts (all 0) range = hypot(X, Z), bearing = atan2(-X, Z).
marker: {type: sphere, sphere_radius_m: 0.05, tag_size_m: 0.16, tag_family: 36h11, forward_m: 0, height_m: 0}

# Rendering (image sensor): s^2 samples per pixel, background grey, sensor noise [grey levels],
# blur [px], Lambertian sphere with ambient fraction and a light direction in the camera frame.
render: {supersampling: 3, background: 60, ground: false, ground_square_m: 0.5, noise_sigma: 2,
         blur_sigma: 0, sphere_albedo: 0.95, ambient: 0.5, light_x: -0.3, light_y: -0.6, light_z: -1}

# Trackers: camera response of the frames, inverted before locating edges (srgb | linear | a gamma
# number such as 2.2); AprilTag pose method (homography | vvs | ortho_iteration), quad_decimate/
# quad_sigma, refine_corners (re-locate the 4 black-square edges with an edge model: true | false);
# sphere: outline fit residual above which a candidate is rejected [px], nearest sphere looked for
# min_range_m [m], local contrast below which a blob is ignored min_contrast [grey levels], and
# max_candidates blobs verified per whole-frame search.
tracker: {response: srgb, pose_method: vvs, quad_decimate: 2, quad_sigma: 0.8, refine_corners: true,
          max_fit_rms_px: 0.6, min_range_m: 0.2, min_contrast: 8, max_candidates: 8}

# Constraints and prescribed performance (paper values)
d_des: 0.75                 # [m]
d_col: 0.0375               # 0.05 d_des [m]
d_con: 2.0                  # = D [m]
beta_con_deg: 45            # = AoV / 2
rho_inf_d: 0.0625           # steady-state bound on e_d [m]
rho_inf_beta_deg: 1.15      # steady-state bound on e_beta [deg]
l_d: 0.5                    # funnel rate [1/s]
l_beta: 0.5                 # funnel rate [1/s]

# Gains that hold the funnel at 30 Hz with a 0.3 m/s leader (README "Reproducing the paper").
# The paper's own k_d = 0.005, k_beta = 0.001 are in paper-gains.yaml.
k_d: 0.3                    # [m/s]
k_beta: 0.0015              # [rad/s]
v_max: 1.2                  # Pioneer 3-DX motor limit [m/s] (0 = none)
omega_max: 5.0              # [rad/s] (0 = none)
xi_margin: 1.0e-6           # xi is clamped to (1 - xi_margin) of the funnel edge
bearing_step_limit: true    # sampled-data guard |omega| <= |beta| / T (README "Reproducing the paper")

marker_loss: {hold_s: 0.5}  # hold the last command this long, then stop

# Initial state of follower i relative to vehicle i-1 (Assumption A1: d_col < d < d_con, |beta| < beta_con)
initial:
  d:         [1.00, 0.90, 1.10, 0.80, 1.20, 0.95, 1.05]   # [m]
  beta_deg:  [5, -4, 6, -3, 4, -6, 3]                    # [deg]
  gamma_deg: [-8, 6, -5, 8, -6, 5, -4]                   # phi_i - phi_{i-1} [deg]

# Leader: starts at rest, cruises at 0.3 m/s, turns left, S-curve, turns right.
leader:
  x: 0
  y: 0
  phi_deg: 0
  start_speed: 0
  ramp_s: 3                 # half-cosine blend of speed and turn rate [s]
  substeps: 10
  segments:
    - {type: straight, duration_s: 12, v: 0.3, omega: 0}
    - {type: turn,     duration_s: 20, v: 0.3, omega: 0.06}    # left, R = 5 m
    - {type: straight, duration_s: 8,  v: 0.3, omega: 0}
    - {type: s_curve,  duration_s: 30, v: 0.3, omega: -0.08}   # right, then left
    - {type: turn,     duration_s: 15, v: 0.3, omega: -0.06}   # right
    - {type: straight, duration_s: 5,  v: 0.3, omega: 0}
