# Makes the shipped test footage (data/sequences/, see its README): one follower behind a leader
# that starts with a sharp S-curve, so that the leader leaves the 90 deg view for some frames while
# the follower's bearing funnel is still wide, then drives a gentler S-curve and a turn.
# 15 frames per second, 8 s, noise sigma 2, JPEG quality 80 (platoon-sim --record-format jpg).
# data/sequences/ was recorded with the earlier grey-void renderer; recording again gives the room.
# The AprilTag plate turns nearly edge-on in the sharp S-curve: those frames are "not visible".
name: record-footage
followers: 1
duration_s: 8
control_rate_hz: 15
seed: 7
sensor: image
camera: {forward_m: 0.15, height_m: 0.20}   # the lab robot of paper.yaml, in its room
marker: {type: apriltag, tag_forward_m: -0.152, tag_height_m: 0.14}
render: {noise_sigma: 2, walls: {texture: ../textures/brick.png}, painting: {texture: ../textures/painting.png}}
initial: {d: 0.9, beta_deg: -5, gamma_deg: 10}
leader:
  ramp_s: 0.5
  segments:
    - {type: straight, duration_s: 1.0, v: 0.15}
    - {type: s_curve,  duration_s: 3.0, v: 0.4, omega: 2.5}
    - {type: s_curve,  duration_s: 2.5, v: 0.25, omega: -0.4}
    - {type: turn,     duration_s: 1.5, v: 0.25, omega: 0.3}
