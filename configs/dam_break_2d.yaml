# 2D dam break: a water column 1 m wide and 2 m high (Martin & Moyce n^2 = 2,
# a = 1 m) collapsing in a closed tank 4 m long, laid out as Koshizuka & Oka.
name: dam_break_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 1.5, output_interval: 0.02, probe_interval: 0.001}
fluid:
  density: 1000
  dp: 0.02
  sound_speed: auto
  blocks:
    - box: {min: [0.0, 0.0], max: [1.0, 2.0]}
domain:
  tank: {min: [0.0, 0.0], max: [4.0, 3.0], open_top: false}
scheme:
  preset: modern
  kernel: wendland_c2
  h_over_dp: 1.5
  viscosity: {model: artificial, alpha: 0.01}
  density_diffusion: {model: fourtakas, delta: 0.1}
  boundary: dbc
  integrator: symplectic
  cfl: 0.2
probes:
  - {name: front, type: front, axis: x}
  - {name: p_wall, type: pressure, at: [4.0, 0.16]}
  - {name: h_mid, type: elevation, x: 2.0}
  - {name: kinetic_energy, type: kinetic_energy}
  - {name: mass, type: mass}
output: {particles: true, fields: [velocity, pressure, density]}
