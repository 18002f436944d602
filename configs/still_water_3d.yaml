# Still water 0.15 m deep in a small 3D tank.
name: still_water_3d
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 2.0, output_interval: 0.1, probe_interval: 0.01}
fluid:
  density: 1000
  dp: 0.025
  blocks:
    - box: {min: [0.0, 0.0, 0.0], max: [0.2, 0.2, 0.15]}
domain:
  tank: {min: [0.0, 0.0, 0.0], max: [0.2, 0.2, 0.25], open_top: true}
scheme:
  preset: modern
probes:
  - {name: p_bottom, type: pressure, at: [0.1, 0.1, 0.0]}
  - {name: surface, type: elevation, x: [0.1, 0.1]}
  - {name: kinetic_energy, type: kinetic_energy}
output: {particles: true, fields: [velocity, pressure, density]}
