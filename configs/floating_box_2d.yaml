# A 2D box of density 500 (0.2 m wide, 0.1 m high) released 0.02 m above its
# floating equilibrium in a tank 1 m wide with water 0.25 m deep: it heaves,
# radiates waves and settles at a draft of half its height (0.05 m).
# Modern preset: pairwise fluid force, body advanced every fluid step.
name: floating_box_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 3.0, output_interval: 0.05, probe_interval: 0.005}
fluid:
  density: 1000
  dp: 0.01
  sound_speed: 16          # 10 sqrt(g H) for H = 0.25 m; heave speeds stay below 0.3 m/s
  blocks:
    - box: {min: [0.0, 0.0], max: [1.0, 0.25]}
domain:
  tank: {min: [0.0, 0.0], max: [1.0, 0.45], open_top: true}
scheme:
  preset: modern
bodies:
  - name: box
    shape: {type: box, size: [0.2, 0.1]}
    position: [0.5, 0.27]    # still-water level 0.25: draft 0.03 at the start
    density: 500
    motion: free
    dofs: [x, z, ry]
coupling: {interval_steps: 1, force: pairwise}
probes:
  - {name: level_left, type: elevation, x: 0.1}
  - {name: level_right, type: elevation, x: 0.9}
  - {name: kinetic_energy, type: kinetic_energy}
output: {particles: true, fields: [velocity, pressure, kind, body]}
