# A 2D wave flume: a piston paddle at the left makes regular waves of
# height H = 0.03 m and period T = 1 s in water 0.25 m deep (kh = 1.20,
# L = 1.304 m, H/L = 0.023; linear wavemaker theory gives a stroke S =
# 25.8 mm), which run 2.5 wavelengths to a damping zone (1.07 L long) at
# the right. The elevation probes stand 1 and 2 wavelengths from the
# paddle's face (x = 0.125 m), with a third 0.3 m (0.23 L) past the one at
# 2 L, so that incident and reflected waves can be told apart there (Goda
# & Suzuki 1976). summary.json has the target wave in its `waves` section.
# dp = 0.0125 m: 20 particles per depth, 2.4 per wave height, 104 per
# wavelength; dp = 0.025 m (the CI test) gives the same first harmonic within
# 2 % in an eighth of the time (README, Wave flumes: measurements).
name: wave_flume_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 10.0, output_interval: 0.5, probe_interval: 0.02}
fluid:
  density: 1000
  dp: 0.0125
  sound_speed: 15.7        # 10 sqrt(g h): 100 times the largest orbital speed (0.1 m/s)
  blocks:
    - box: {min: [0.125, 0.0], max: [4.9, 0.25]}   # from the paddle's face
domain:
  tank: {min: [0.0, 0.0], max: [4.9, 0.45], open_top: true}
scheme:
  preset: modern
bodies:
  - name: paddle
    shape: {type: box, size: [0.05, 0.45]}
    position: [0.1, 0.225]   # face at x = 0.125, from the floor to 0.45 m
    density: 1000
    motion: prescribed       # moved by the waves section
waves:
  paddle: paddle
  type: piston
  height: 0.03
  period: 1.0
  depth: 0.25
  ramp: 2.0
  second_order: false
  absorption: none
damping_zones:
  - {start: 3.4, end: 4.8, strength: 10}
probes:
  - {name: eta_1L, type: elevation, x: 1.429}
  - {name: eta_2L, type: elevation, x: 2.733}
  - {name: eta_2L_b, type: elevation, x: 3.033}
output: {particles: false}
