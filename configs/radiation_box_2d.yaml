# Radiation test (issue 13, item 3): a rectangular section, beam B = 0.2 m and
# draft T = 0.1 m (B/T = 2), forced in heave z = r(t) z_a sin(omega t) with
# z_a = 0.01 m (0.1 T) in water h = 0.25 m deep (h/T = 2.5), with a damping
# zone one wavelength long at each end of the tank. Here omega sqrt(B/2g) =
# 1.0: omega = 9.9045 rad/s, T = 0.6344 s, L = 0.620 m (kh = 2.53); the ramp
# is 2 periods, the run 8. tools/radiation_sph.py fits the first harmonic of
# the fluid's heave force over whole periods after the ramp (less rho g B z)
# and gives the added mass a33 and damping b33 against tools/radiation.py;
# `tools/radiation_sph.py sweep` runs other frequencies with --set (the tank,
# zones and period scale with the wavelength). dp = 0.01: 20 particles per
# beam, 10 per draft, 62 per wavelength here; the CI test runs dp = 0.02.
name: radiation_box_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 5.0752, output_interval: 5.0752, probe_interval: 0.012688}
fluid:
  density: 1000
  dp: 0.01
  sound_speed: 15.7        # 10 sqrt(g h); the body moves at 0.1 m/s at most
  blocks:
    - box: {min: [-1.07, 0.0], max: [1.07, 0.25]}
domain:
  tank: {min: [-1.07, 0.0], max: [1.07, 0.45], open_top: true}
scheme:
  preset: modern
bodies:
  - name: box
    shape: {type: box, size: [0.2, 0.2]}
    position: [0.0, 0.25]    # centre on the still-water line: draft 0.1
    density: 500
    motion: prescribed
    prescribed: {type: sinusoid, amplitude: [0, 0.01], period: 0.6344, ramp: 1.2688}
damping_zones:               # 0.3 m from the body's sides, one wavelength long, beta = 1.6 omega
  - {start: 0.4, end: 1.02, strength: 16}
  - {start: -0.4, end: -1.02, strength: 16}
probes:                      # the radiated waves, 0.25 m from the body's sides
  - {name: eta_right, type: elevation, x: 0.35}
  - {name: eta_left, type: elevation, x: -0.35}
output: {particles: false}
