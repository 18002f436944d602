# Free-falling 30 deg wedge entering calm water at 6.15 m/s (Zhao, Faltinsen
# & Aarsnes 1996: breadth 0.5 m, 241 kg per metre, heave only as in the
# drop-test rig). The study (Vandamme, Zou & Reeve): cubic spline,
# coefh 0.95, laminar + SPS with nu = 8e-7, dp = 10 mm.
#
# Shape: keel at the origin, top edge H = 0.25 tan 30 = 0.14434 m above it,
# centroid 2H/3 = 0.09623 m above the keel. The keel starts 1 mm above the
# still-water level z = 1.0, so the centre of mass is at z = 1.09723.
# The wedge's chine is wetted (Wagner) at a penetration of 0.092 m, about
# 0.016 s after impact; the run ends at 0.03 s.
#
# Tank: 2 m wide (x in [-1, 1], 8 breadths) and 1 m of water (more than ten
# times the final penetration below the keel); the flow the wedge sets up
# decays as (c/r)^2 with c <= 0.25 m, so the walls do not change the force
# noticeably before 0.03 s (acoustic waves reflect, but the SPH pressure
# waves are numerical at c0 = 10 V anyway). Open top.
#
# Pressure probes on the keel line x = 0, every 10 mm below the surface:
# each reads the keel pressure as the keel reaches it (the scene cannot
# attach a probe to a moving body).
name: wedge_30_free_fall
dimension: 2
gravity: [0, -9.81]
time: {end: 0.03, output_interval: 0.001, probe_interval: 0.0001}
fluid:
  density: 1000
  dp: 0.01
  sound_speed: auto
  blocks:
    - box: {min: [-1.0, 0.0], max: [1.0, 1.0]}
domain:
  tank: {min: [-1.0, 0.0], max: [1.0, 1.6], open_top: true}
scheme:
  preset: paper
  kernel: cubic_spline
  coefh: 0.95
  viscosity: {model: laminar_sps, nu: 8.0e-7}
  shepard_every: 30
coupling: {interval_steps: 10, force: pressure_integration}
bodies:
  - name: wedge
    shape: {type: wedge, breadth: 0.5, deadrise_deg: 30}
    position: [0.0, 1.09723]
    mass: 241
    motion: free
    velocity: [0, -6.15]
    dofs: [z]
    shell: {placement: lattice}
probes:
  - {name: keel_p_010, type: pressure, at: [0.0, 0.990]}
  - {name: keel_p_020, type: pressure, at: [0.0, 0.980]}
  - {name: keel_p_030, type: pressure, at: [0.0, 0.970]}
  - {name: keel_p_040, type: pressure, at: [0.0, 0.960]}
  - {name: keel_p_050, type: pressure, at: [0.0, 0.950]}
  - {name: keel_p_060, type: pressure, at: [0.0, 0.940]}
  - {name: keel_p_070, type: pressure, at: [0.0, 0.930]}
  - {name: keel_p_080, type: pressure, at: [0.0, 0.920]}
  - {name: keel_p_090, type: pressure, at: [0.0, 0.910]}
  - {name: keel_p_100, type: pressure, at: [0.0, 0.900]}
  - {name: keel_p_110, type: pressure, at: [0.0, 0.890]}
  - {name: keel_p_120, type: pressure, at: [0.0, 0.880]}
  - {name: keel_p_130, type: pressure, at: [0.0, 0.870]}
  - {name: keel_p_140, type: pressure, at: [0.0, 0.860]}
output: {particles: true, fields: [velocity, pressure, density, kind, body]}
