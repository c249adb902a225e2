leader:
  segments:
    - {type: straight, duration_s: 1, v: 0.1}
