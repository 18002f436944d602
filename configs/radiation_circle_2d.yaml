# Radiation test (issue 13, item 3) on a section without corners: a circle of
# radius R = 0.1 m centred on the still-water line (beam B = 0.2 m, draft
# T = 0.1 m, as configs/radiation_box_2d.yaml), forced in heave
# z = r(t) z_a sin(omega t) with z_a = 0.01 m (0.1 R) in water h = 0.25 m
# deep, with a damping zone one wavelength long at each end of the tank.
# omega sqrt(B/2g) = 1.0 here: omega = 9.9045 rad/s, T = 0.6344 s,
# L = 0.620 m; the ramp is 2 periods, the run 8. tools/radiation_sph.py fits
# a33 and b33 against tools/radiation.py's BEM for the half-immersed circle;
# `tools/radiation_sph.py sweep --scene configs/radiation_circle_2d.yaml`
# runs other frequencies. The box's damping is twice the BEM's, the circle's
# within 10 %: the excess is the box's sharp corners (README, "Radiation").
name: radiation_circle_2d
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
  - name: circle
    shape: {type: circle, radius: 0.1}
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
