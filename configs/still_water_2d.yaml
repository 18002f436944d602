# Still water 0.3 m deep in a 2D tank: must stay at rest with a hydrostatic
# bottom pressure rho g H.
name: still_water_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 2.0, output_interval: 0.1, probe_interval: 0.01}
fluid:
  density: 1000
  dp: 0.01
  blocks:
    - box: {min: [0.0, 0.0], max: [0.6, 0.3]}
domain:
  tank: {min: [0.0, 0.0], max: [0.6, 0.45], open_top: true}
scheme:
  preset: modern
probes:
  - {name: p_bottom, type: pressure, at: [0.3, 0.0]}
  - {name: surface, type: elevation, x: 0.3}
  - {name: kinetic_energy, type: kinetic_energy}
output: {particles: true, fields: [velocity, pressure, density]}
