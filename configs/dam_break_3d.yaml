# Small 3D dam break: a column 0.3 m long, 0.2 m wide and 0.6 m high in a
# closed tank 1.2 m long (the 2D case at a third of the size, in 3D).
name: dam_break_3d
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.6, output_interval: 0.02, probe_interval: 0.002}
fluid:
  density: 1000
  dp: 0.02
  blocks:
    - box: {min: [0.0, 0.0, 0.0], max: [0.3, 0.2, 0.6]}
domain:
  tank: {min: [0.0, 0.0, 0.0], max: [1.2, 0.2, 0.8]}
scheme:
  preset: modern
probes:
  - {name: front, type: front, axis: x}
  - {name: p_wall, type: pressure, at: [1.2, 0.1, 0.04]}
  - {name: mass, type: mass}
output: {particles: true, fields: [velocity, pressure, density]}
