# A 3D box of density 500 (0.2 x 0.2 x 0.1 m) released 0.02 m above its
# floating equilibrium and tilted 5 degrees about x, in a tank 0.8 m x 0.8 m
# with water 0.3 m deep: it heaves and rolls back, radiating waves, and
# settles level at a draft of half its height (0.05 m). Coarse: dp = 0.02 m
# (10 x 10 x 5 particles across the box), about 55 000 particles.
name: floating_box_3d
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 2.0, output_interval: 0.05, probe_interval: 0.005}
fluid:
  density: 1000
  dp: 0.02
  sound_speed: 18          # 10 sqrt(g H) for H = 0.3 m
  blocks:
    - box: {min: [0.0, 0.0, 0.0], max: [0.8, 0.8, 0.3]}
domain:
  tank: {min: [0.0, 0.0, 0.0], max: [0.8, 0.8, 0.45], open_top: true}
scheme:
  preset: modern
bodies:
  - name: box
    shape: {type: box, size: [0.2, 0.2, 0.1]}
    position: [0.4, 0.4, 0.32]   # still-water level 0.3: draft 0.03 at the start
    orientation: [5, 0, 0]
    density: 500
    motion: free
coupling: {interval_steps: 1, force: pairwise}
probes:
  - {name: level_corner, type: elevation, x: [0.1, 0.1]}
  - {name: level_side, type: elevation, x: [0.7, 0.4]}
  - {name: kinetic_energy, type: kinetic_energy}
output: {particles: true, fields: [velocity, pressure, kind, body]}
