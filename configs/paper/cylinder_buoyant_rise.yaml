# Buoyant cylinder released from rest: D = 0.5 m, 250 kg/m3, centre 1 m
# below the surface of water 1.5 m deep. The study (Vandamme, Zou & Reeve):
# dp = 17.5 mm (about 14,500 particles), coefh 0.84, laminar + SPS 1e-6.
# References: the initial acceleration g (rho - rho_b)/(rho + rho_b) =
# 5.886 m/s2 (deep-water added mass of a circle = displaced mass) and the
# floating draft at rest (the circular segment holding a quarter of the
# circle's area: draft 0.1490 m).
#
# Tank: 4 m wide (x in [-2, 2], 8 diameters; the study's particle count
# suggests about 3 m), water 1.5 m deep: the added mass of a circle 1 m
# below the surface and 2 D from each wall is within a few per cent of the
# unbounded value, so the initial acceleration is not changed by the walls;
# the radiated surface waves reach the walls after ~1.3 s and come back
# after the first rise (~0.6 s), so the later oscillation is tank-dependent.
# The run ends at 2.5 s.
name: cylinder_buoyant_rise
dimension: 2
gravity: [0, -9.81]
time: {end: 2.5, output_interval: 0.05, probe_interval: 0.002}
fluid:
  density: 1000
  dp: 0.0175
  sound_speed: auto
  blocks:
    - box: {min: [-2.0, 0.0], max: [2.0, 1.5]}
domain:
  tank: {min: [-2.0, 0.0], max: [2.0, 3.0], open_top: true}
scheme:
  preset: paper
  kernel: cubic_spline
  coefh: 0.84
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
    density: 250
    motion: free
    shell: {placement: lattice}
probes:
  - {name: eta_000, type: elevation, x: 0.0}
  - {name: eta_m050, type: elevation, x: -0.5}
  - {name: eta_p050, type: elevation, x: 0.5}
output: {particles: true, fields: [velocity, pressure, density, kind, body]}
