# Two free 2D boxes (0.15 m x 0.08 m, density 500) dropped 3 cm onto water
# 0.3 m deep while moving toward each other at 0.4 m/s: they meet as they
# enter the water, bounce (restitution 0.2) without interpenetrating
# (Bullet body-body contacts), then drift and float at a draft of half
# their height. The tank walls are contacts too.
name: two_bodies_collide_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 3.0, output_interval: 0.02, probe_interval: 0.002}
fluid:
  density: 1000
  dp: 0.01
  sound_speed: 20          # 10 sqrt(g H) for H = 0.3 m; entry speeds stay below 1 m/s
  blocks:
    - box: {min: [0.0, 0.0], max: [1.2, 0.3]}
domain:
  tank: {min: [0.0, 0.0], max: [1.2, 0.6], open_top: true}
scheme:
  preset: modern
bodies:
  - name: left
    shape: {type: box, size: [0.15, 0.08]}
    position: [0.525, 0.37]
    density: 500
    motion: free
    velocity: [0.4, 0.0]
    contact: {restitution: 0.2, friction: 0.3}
  - name: right
    shape: {type: box, size: [0.15, 0.08]}
    position: [0.735, 0.37]
    density: 500
    motion: free
    velocity: [-0.4, 0.0]
    contact: {restitution: 0.2, friction: 0.3}
collisions: {enabled: true}
coupling: {interval_steps: 1, force: pairwise}
probes:
  - {name: level_left, type: elevation, x: 0.05}
  - {name: level_right, type: elevation, x: 1.15}
output: {particles: true, fields: [velocity, pressure, kind, body]}
