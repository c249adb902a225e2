# The marker on every vehicle and the camera mount of every follower (platoon-sim --record).
marker: {type: sphere, sphere_radius_m: 0.05, tag_size_m: 0.16, tag_family: 36h11, forward_m: 0, height_m: 0}
camera_mount: {forward_m: 0, height_m: 0}
# AprilTag ids: vehicle k carries id k (the leader 0); follower i looks for id i - 1.
