# The simulation study of Verginis, Bechlioulis, Dimarogonas, Kyriakopoulos, "Decentralized 2-D
# Control of Vehicular Platoons under Limited Visual Feedback", IROS 2015, Section IV.
# SI units unless a key says otherwise (_deg). Every key is listed; see docs/simulator.md "Scenario files".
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
# (relative paths are relative to this file; name is needed only when the file holds several
# cameras; with distortion: true the image sensor renders through
# the file's distortion model, as the trackers undistort with it). forward_m / height_m: camera on
# the follower [m] (defaults 0, 0); here at the front face of the body (render.bodies), 0.20 m up.
camera: {range_m: 2.0, aov_deg: 90, forward_m: 0.15, height_m: 0.20}

# Marker on every vehicle (image sensor), each type on its own mount [m] (defaults 0):
#   sphere: radius sphere_radius_m, centre sphere_height_m above the reference point, on a mast
#     standing on the body top;
#   apriltag: plate on the rear face, centre tag_forward_m along body x (< 0: behind) and
#     tag_height_m up; tag_size_m = black-square edge (the plate, white border included, is 1.25 x
#     that for 36h11); vehicle k carries id k.
# With these mounts, over the funnel (d >= 0.69 m) and down to d = 0.5 m, the marker stays in the
# 90 x 74 deg view and the predecessor's body never covers it (the camera looks over the body top
# at the sphere, straight at the plate).
marker: {type: sphere, sphere_radius_m: 0.05, tag_size_m: 0.16, tag_family: 36h11, sphere_height_m: 0.40,
         tag_forward_m: -0.152, tag_height_m: 0.14}

# Rendering (image sensor). render.scene chooses the world:
#   room: a floor, four walls with a door and a painting, lights, and every vehicle ahead of the
#         camera drawn as a body with its marker's mount (the follower's own body is not drawn);
#   void: the markers alone in front of a uniform grey, a test pattern.
render:
  scene: room                 # room | void (default room)
  supersampling: 3            # s: s^2 samples in every pixel that holds an edge (default 3)
  background: 60              # void only: background grey level, linear 0..255 (default 60)
  # Camera response, applied in this order: exposure gain -> vignetting -> noise -> saturation at
  # 255 -> encoding -> 8 bit.
  exposure: 1.0               # gain: a white surface under unit irradiance reads 255 (default 1)
  vignetting: 0.25            # light lost at the image corners, falloff 1 - k (r / r_corner)^2, k in [0, 1) (default 0.25)
  noise_sigma: 2              # Gaussian sensor noise [grey levels of the linear signal], added before encoding (default 2)
  gamma: srgb                 # encoding: srgb | linear | a number g > 0 (x^(1/g)) (default srgb)
  blur_sigma: 0               # optical Gaussian blur [px], on the linear image (default 0)
  exposure_s: 0.003           # integration time [s] (motion blur), 0 = none, <= 1 / control_rate_hz (default 0.003)
  # Lighting: every surface is Lambertian, irradiance = ambient + sum of intensity * max(0, n . l)
  # over directional lights (l = direction towards the light, world frame, at most 4).
  ambient: 0.5                # (default 0.5)
  lights:                     # (default: these two)
    - {x: -0.3, y: 0.2, z: 1.0, intensity: 0.45}    # overhead
    - {x: -1.0, y: -0.5, z: 0.5, intensity: 0.3}    # low, from behind the platoon's start heading
  sphere_albedo: 0.95         # reflectance of the sphere (default 0.95)
  tag_black: 0.05             # reflectance of the tag's black print (default 0.05)
  tag_white: 0.9              # reflectance of the tag's white paper (default 0.9)
  # Floor at z = 0, fixed to the world. pattern: uniform (albedo_a) | checker (squares of square_m,
  # albedo_a at the world origin's square, albedo_b next to it) | image (texture tiled every tile_m,
  # times albedo_a). Defaults as here.
  floor: {pattern: checker, square_m: 0.25, albedo_a: 0.30, albedo_b: 0.55, texture: "", tile_m: 1.0}
  # Four walls distance_m from the camera along world x and y (>= camera.range_m) and a ceiling at
  # height_m. The room travels with the camera (it does not turn with it), so a long run never leaves
  # it. texture: tiled every tile_m, times albedo ("" = uniform). Defaults as here, but texture "".
  walls: {distance_m: 3.0, height_m: 2.5, albedo: 0.75, texture: ../textures/brick.png, tile_m: 1.0}
  # Panels on every wall, centred offset_m along it from the wall's centre, bottom_m above the floor:
  # a white door as bright as the marker, and a painting (texture stretched over it, "" = uniform).
  # Defaults as here, but the painting's texture "".
  door: {enabled: true, width_m: 0.9, height_m: 2.0, bottom_m: 0, offset_m: 0, albedo: 0.95, texture: ""}
  painting: {enabled: true, width_m: 1.2, height_m: 0.8, bottom_m: 1.0, offset_m: -1.4, albedo: 0.8,
             texture: ../textures/painting.png}
  # Vehicle bodies: a box centred on the reference point, clearance_m above the floor, on four wheels
  # (cylinders at x = +-(length_m / 2 - wheel_radius_m), outside the box); the sphere's mast runs from
  # the body top to the sphere. A small lab robot; defaults as here.
  bodies: {enabled: true, length_m: 0.30, width_m: 0.24, height_m: 0.22, clearance_m: 0.03, albedo: 0.12,
           wheel_radius_m: 0.045, wheel_width_m: 0.03, wheel_albedo: 0.04, mast_radius_m: 0.006, mast_albedo: 0.35}

# Trackers: camera response of the frames, inverted before locating edges (srgb | linear | a gamma
# number such as 2.2; the image sensor uses render.gamma instead, the simulated camera's own); AprilTag pose method (homography | vvs | ortho_iteration), quad_decimate/
# quad_sigma, refine_corners (re-locate the 4 black-square edges with an edge model: true | false);
# sphere: outline fit residual above which a candidate is rejected [px], nearest sphere looked for
# min_range_m [m], local contrast below which a blob is ignored min_contrast [grey levels], and
# max_candidates the breadth of a whole-frame sphere search (20 x that many blobs, 4 x circles).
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

# Gains that hold the funnel at 30 Hz with a 0.3 m/s leader (docs/paper.md "Gains").
# The paper's own k_d = 0.005, k_beta = 0.001 are in paper-gains.yaml.
k_d: 0.3                    # [m/s]
k_beta: 0.0015              # [rad/s]
v_max: 1.2                  # Pioneer 3-DX motor limit [m/s] (0 = none)
omega_max: 5.0              # [rad/s] (0 = none)
xi_margin: 1.0e-6           # xi is clamped to (1 - xi_margin) of the funnel edge
bearing_step_limit: true    # sampled-data guard |omega| <= |beta| / T (docs/paper.md "The sampled-data guard")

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
  substeps: 10              # midpoint sub-steps per control period where the command varies
  segments:
    - {type: straight, duration_s: 12, v: 0.3, omega: 0}
    - {type: turn,     duration_s: 20, v: 0.3, omega: 0.06}    # left, R = 5 m
    - {type: straight, duration_s: 8,  v: 0.3, omega: 0}
    - {type: s_curve,  duration_s: 30, v: 0.3, omega: -0.08}   # right, then left
    - {type: turn,     duration_s: 15, v: 0.3, omega: -0.06}   # right
    - {type: straight, duration_s: 5,  v: 0.3, omega: 0}
