# A flap-type wave energy converter: a buoyant vertical plate (0.04 m x
# 0.45 m, density 300) hinged to the ground 3 cm above the tank floor, with a
# rotational spring and damper (the power take-off), in water 0.35 m deep,
# pitched by waves from a piston paddle (prescribed sinusoid) at the left.
# The hinge axis is y (the loader stores a 2D hinge as (0, -1, 0), so that
# angles are counter-clockwise in the x-z view like angle_deg).
name: hinged_flap_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 6.0, output_interval: 0.05, probe_interval: 0.005}
fluid:
  density: 1000
  dp: 0.01
  sound_speed: 20          # 10 sqrt(g H) for H = 0.35 m
  blocks:
    - box: {min: [0.1, 0.0], max: [2.0, 0.35]}   # from the paddle's face: no water trapped behind it
domain:
  tank: {min: [0.0, 0.0], max: [2.0, 0.6], open_top: true}
scheme:
  preset: modern
bodies:
  - name: paddle
    shape: {type: box, size: [0.04, 0.5]}
    position: [0.08, 0.25]
    density: 1000
    motion: prescribed
    prescribed: {type: sinusoid, amplitude: [0.04, 0.0], period: 1.5}
  - name: flap
    shape: {type: box, size: [0.04, 0.45]}
    position: [1.2, 0.255]  # bottom 0.03 m above the floor, top 0.13 m above the water
    density: 300
    motion: free
    contact: {restitution: 0.0, friction: 0.5}
joints:
  - {name: pto, type: hinge, body: flap, other: ground, pivot: [1.2, 0.03], stiffness: 5.0,
     damping: 2.0, rest_angle_deg: 0}
coupling: {interval_steps: 1, force: pairwise}
probes:
  - {name: eta_front, type: elevation, x: 0.9}
  - {name: eta_back, type: elevation, x: 1.6}
  - {name: p_flap_front, type: pressure, at: [1.17, 0.1]}
output: {particles: true, fields: [velocity, pressure, kind, body]}
