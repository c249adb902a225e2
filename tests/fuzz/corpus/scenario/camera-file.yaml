name: camera file
followers: 2
sensor: image
camera: {file: ../../calib/camera-90deg.xml, name: camera-90deg, distortion: false, forward_m: 0.1, height_m: 0.2}
marker: {type: sphere, sphere_radius_m: 0.05, sphere_height_m: 0.2}
render: {scene: void, supersampling: 2, gamma: linear}
initial: {d: [0.8, 0.9], beta_deg: [2, -2], gamma_deg: 0}
leader: {segments: [{type: straight, duration_s: 2, v: 0.2}]}
