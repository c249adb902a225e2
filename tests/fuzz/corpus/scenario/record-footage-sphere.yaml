# Makes the shipped sphere footage (data/sequences/sphere, see data/sequences/README.md): one
# follower, its motors limited to 0.3 m/s, behind a leader that pulls away at 0.9 m/s (out of the
# 2 m range: frames "not visible", the follower holds, then stops), reverses back into view (the
# tracker re-acquires) and ends with an S-curve.
# 15 frames per second, 8 s, noise sigma 2, JPEG quality 80 (platoon-sim --record-format jpg).
# data/sequences/ was recorded with the earlier grey-void renderer; recording again gives the room.
name: record-footage-sphere
followers: 1
duration_s: 8
control_rate_hz: 15
seed: 11
sensor: image
camera: {forward_m: 0.15, height_m: 0.20}   # the lab robot of paper.yaml, in its room
marker: {type: sphere, sphere_height_m: 0.40}
render: {noise_sigma: 2, walls: {texture: ../textures/brick.png}, painting: {texture: ../textures/painting.png}}
v_max: 0.3
initial: {d: 0.9, beta_deg: -5, gamma_deg: 10}
leader:
  ramp_s: 0.5
  segments:
    - {type: straight, duration_s: 1.0, v: 0.2}
    - {type: straight, duration_s: 2.5, v: 0.9}
    - {type: straight, duration_s: 2.0, v: -0.7}
    - {type: s_curve,  duration_s: 2.5, v: 0.25, omega: 0.6}
