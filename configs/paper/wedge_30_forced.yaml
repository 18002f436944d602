# Wedge forced into still water at a constant 2 m/s, deadrise 30 deg
# (Vandamme, Zou & Reeve, "Modelling Floating Object Entry and Exit Using
# SPH": cubic spline, coefh 0.92, Shepard filter, laminar viscosity 1e-6,
# dp = 2.5 mm at the study level).
#
# Geometry: breadth 0.6 m (the study does not give it; only the self-similar
# range matters, i.e. the wetted half-width c well below the half-breadth
# 0.3 m). The wedge's shape has its keel at the origin; its centroid lies
# 2H/3 = 0.11547 m above the keel (H = (b/2) tan(deadrise) = 0.17321 m).
# The keel starts 1 mm above the still-water level z = 0.8, so the centre
# of mass is at z = 0.801 + 0.11547 = 0.91647.
# Wagner's wetted half-width reaches the chine at a penetration
# h = 0.3 / ((pi/2) cot(deadrise)) = 0.1103 m; the run ends at
# t = 0.045 s (h = 0.090 m), inside that range.
#
# Tank: 1.6 m wide (x in [-0.8, 0.8]) and 0.8 m of water, i.e. at least 2.6
# times the largest wetted half-width to each side and 1.5 times it below
# the keel at the end time; the potential-flow disturbance decays as
# (c/r)^2, so the walls change the force by well under 5 % before the end
# time. Open top: the wedge enters from above.
name: wedge_30_forced
dimension: 2
gravity: [0, -9.81]
time: {end: 0.045, output_interval: 0.0045, probe_interval: 0.0005}
fluid:
  density: 1000
  dp: 0.0025
  sound_speed: auto
  blocks:
    - box: {min: [-0.8, 0.0], max: [0.8, 0.8]}
domain:
  tank: {min: [-0.8, 0.0], max: [0.8, 1.6], open_top: true}
scheme:
  preset: paper
  kernel: cubic_spline
  coefh: 0.92
  viscosity: {model: laminar_sps, nu: 1.0e-6}
  shepard_every: 30
coupling: {interval_steps: 10, force: pressure_integration}
bodies:
  - name: wedge
    shape: {type: wedge, breadth: 0.6, deadrise_deg: 30}
    position: [0.0, 0.91647]
    density: 1000
    motion: prescribed
    velocity: [0, -2]
    shell: {placement: lattice}
probes:
  - {name: keel_p_020, type: pressure, at: [0.0, 0.780]}
  - {name: keel_p_040, type: pressure, at: [0.0, 0.760]}
  - {name: keel_p_060, type: pressure, at: [0.0, 0.740]}
output: {particles: true, fields: [velocity, pressure, density, kind, body]}
