# Cylinder forced up through the free surface (water exit): D = 0.5 m,
# 1000 kg/m3, centre 1 m below still water 1.5 m deep, moving up at a
# constant 1 m/s. The study (Vandamme, Zou & Reeve): dp = 20 mm,
# coefh 0.85, laminar + SPS 1e-6. No public data: the report gives the
# free-surface profiles, their left-right symmetry and the water layer over
# the cylinder against time (elevation probes, x = 0 and symmetric pairs).
#
# The cylinder's top reaches the still-water level at t = 0.75 s and its
# bottom at t = 1.25 s; the run ends at 1.3 s.
#
# Tank: 4 m wide (x in [-2, 2], 8 diameters), water 1.5 m deep. The
# surface disturbance stays within about 2 D of the axis before the end
# time (gravity waves of the lifted hump travel ~1.5 m/s * 0.5 s), so the
# side walls at 4 D do not change it. Open top, room above for the exit.
name: cylinder_exit_forced
dimension: 2
gravity: [0, -9.81]
time: {end: 1.3, output_interval: 0.05, probe_interval: 0.01}
fluid:
  density: 1000
  dp: 0.02
  sound_speed: auto
  blocks:
    - box: {min: [-2.0, 0.0], max: [2.0, 1.5]}
domain:
  tank: {min: [-2.0, 0.0], max: [2.0, 3.0], open_top: true}
scheme:
  preset: paper
  kernel: cubic_spline
  coefh: 0.85
  viscosity: {model: laminar_sps, nu: 1.0e-6}
  shepard_every: 30
  # Monaghan's artificial pressure (on in the paper preset) is off here: with
  # it this case stops unstable (dp 25 mm: the buoyant cylinder at 0.48 s, the
  # exit at 0.30 s; fluid shot out at 10-37 m/s where the wake's pressure is
  # negative), also on fluid-fluid pairs only, with density diffusion or with
  # Adami walls; without it the case runs to the end (README).
  tensile_correction: false
coupling: {interval_steps: 10, force: pressure_integration}
bodies:
  - name: cylinder
    shape: {type: circle, radius: 0.25}
    position: [0.0, 0.5]
    density: 1000
    motion: prescribed
    velocity: [0, 1]
    shell: {placement: lattice}
probes:
  - {name: eta_m150, type: elevation, x: -1.50}
  - {name: eta_m100, type: elevation, x: -1.00}
  - {name: eta_m075, type: elevation, x: -0.75}
  - {name: eta_m050, type: elevation, x: -0.50}
  - {name: eta_m040, type: elevation, x: -0.40}
  - {name: eta_m030, type: elevation, x: -0.30}
  - {name: eta_m020, type: elevation, x: -0.20}
  - {name: eta_m010, type: elevation, x: -0.10}
  - {name: eta_p000, type: elevation, x: 0.00}
  - {name: eta_p010, type: elevation, x: 0.10}
  - {name: eta_p020, type: elevation, x: 0.20}
  - {name: eta_p030, type: elevation, x: 0.30}
  - {name: eta_p040, type: elevation, x: 0.40}
  - {name: eta_p050, type: elevation, x: 0.50}
  - {name: eta_p075, type: elevation, x: 0.75}
  - {name: eta_p100, type: elevation, x: 1.00}
  - {name: eta_p150, type: elevation, x: 1.50}
output: {particles: true, fields: [velocity, pressure, density, kind, body]}
