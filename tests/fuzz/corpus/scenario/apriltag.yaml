followers: 1
sensor: image
camera: {range_m: 3, aov_deg: 80}
d_con: 2.5
beta_con_deg: 40
marker: {type: apriltag, tag_size_m: 0.12, tag_family: 36h11, tag_forward_m: -0.15, tag_height_m: 0.1}
tracker: {pose_method: homography, quad_decimate: 1, quad_sigma: 0, max_fit_rms_px: 0.5}
sensor_noise: {range_sigma_m: 0.005, bearing_sigma_deg: 0.2}
marker_loss: {hold_s: 0.2}
bearing_step_limit: false
v_max: 1
omega_max: 2
#set tracker.quad_decimate=2
leader: {segments: [{type: turn, duration_s: 3, v: 0.2, omega: -0.2}]}
