# A 2D flume closed by a vertical wall 3.1 m (2.4 wavelengths) from a
# bottom-hinged flap paddle with active absorption: the flap makes regular
# waves of H = 0.03 m, T = 1 s in water 0.25 m deep (kh = 1.20, L = 1.304 m;
# linear wavemaker theory: stroke 46.7 mm at the still-water line, 5.3
# degrees), the wall sends them back, and the paddle absorbs them by
# correcting its motion from the elevation it measures in front of itself
# (Schaffer & Klopman 2000), so the flume does not fill with re-reflected
# waves. Probes eta_a and eta_b (0.3 m = 0.23 L apart) separate the waves
# going each way (Goda & Suzuki 1976); summary.json has the target wave,
# the absorption's gain, probe and delay in its `waves` section, and
# probes.csv the absorption's own columns (measured and target elevation at
# its probe, the correction of the stroke).
# dp = 0.0125 m: 20 particles per depth, 2.4 per wave height (the CI test
# runs dp = 0.025 m; README, Wave flumes: measurements).
name: wave_flume_flap_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 11.5, output_interval: 0.5, probe_interval: 0.02}
fluid:
  density: 1000
  dp: 0.0125
  sound_speed: 15.7        # 10 sqrt(g h)
  blocks:
    - box: {min: [0.125, 0.0], max: [3.2, 0.25]}
domain:
  tank: {min: [0.0, 0.0], max: [3.2, 0.45], open_top: true}
scheme:
  preset: modern
bodies:
  - name: flap
    shape: {type: box, size: [0.05, 0.45]}
    position: [0.1, 0.225]   # face at x = 0.125; turns about (0.1, 0)
    density: 1000
    motion: prescribed
waves:
  paddle: flap
  type: flap
  hinge: 0.0
  height: 0.03
  period: 1.0
  depth: 0.25
  ramp: 1.5
  absorption: active
probes:
  - {name: eta_a, type: elevation, x: 0.7}
  - {name: eta_b, type: elevation, x: 1.0}
output: {particles: false}
