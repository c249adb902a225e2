#set k_d=0.4
#set leader.segments.1.v=0.2
#set initial.beta_deg=[5,-5,0]
followers: 3
duration_s: 5
leader:
  start_speed: 0.1
  segments:
    - {type: straight, duration_s: 1, v: 0.1}
    - {type: turn, duration_s: 2, v: 0.2, omega: 0.1}
    - {type: s_curve, duration_s: 2, v: 0.2, omega: 0.05}
