#set k_d.x=1
k_d: 0.3
leader: {segments: [{type: straight, duration_s: 1, v: 0.1}]}
