# A moored box in regular waves for 60 wave periods (issue 13, items 2 and
# 5): the section of wave_response_box_2d.yaml (0.2 m x 0.2 m, density 500,
# floating at half its height; centre of gravity 0.035 m below the box
# centre, roll inertia 0.109 kg m^2/m) in the same piston flume with active
# absorption and a damping zone, held by two lumped-mass chains (1 kg/m in
# air, 10 mm, EA 500 N, 0.7 m long, 30 segments) from anchors on the floor
# 0.65 m either side of the box to its lower corners: 0.55 m span, 0.15 m
# rise, about 0.35 m of each on the floor (in 2D each line stands for one
# line per metre of the section's depth). T = 1.0 s, H = 0.02 m in
# h = 0.25 m (L = 1.304 m, kh = 1.2); the box 1.5 L from the paddle's face,
# the damping zone (one wavelength) 0.3 m past the right anchor. moorings.csv
# has each line's fairlead tension and its force on the box at every probe
# row; probes 0.5 L and 0.75 L from the paddle (incident and reflected
# waves), one at the box's x is not set (the box is there).
# dp = 0.025: 4 particles per draft, 52 per wavelength, 10 per depth; 60 s
# of waves.
name: moored_box_waves_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 60.0, output_interval: 60.0, probe_interval: 0.02}
fluid:
  density: 1000
  dp: 0.025
  sound_speed: 15.7        # 10 sqrt(g h)
  blocks:
    - box: {min: [0.125, 0.0], max: [4.921, 0.25]}   # from the paddle's face
domain:
  tank: {min: [0.0, 0.0], max: [4.921, 0.45], open_top: true}
scheme:
  preset: modern
bodies:
  - name: paddle
    shape: {type: box, size: [0.05, 0.45]}
    position: [0.1, 0.225]   # face at x = 0.125
    density: 1000
    motion: prescribed       # moved by the waves section
  - name: box
    shape: {type: box, size: [0.2, 0.2]}
    center_of_mass: [0, -0.035]
    inertia: 0.109
    position: [2.081, 0.215] # the centre of mass: the box centre on the still-water line
    density: 500
    motion: free
    dofs: [x, z, ry]
moorings:
  - {name: chain_left, body: box, anchor: [1.431, 0.0], fairlead: [-0.1, -0.065], law: lumped,
     segments: 30, length: 0.7, diameter: 0.01, mass_per_length: 1.0, ea: 500,
     damping_ratio: 0.5, cd_normal: 1.2, cd_axial: 0.4, ca_normal: 1.0,
     seabed: {level: 0.0, friction: 0.3}}
  - {name: chain_right, body: box, anchor: [2.731, 0.0], fairlead: [0.1, -0.065], law: lumped,
     segments: 30, length: 0.7, diameter: 0.01, mass_per_length: 1.0, ea: 500,
     damping_ratio: 0.5, cd_normal: 1.2, cd_axial: 0.4, ca_normal: 1.0,
     seabed: {level: 0.0, friction: 0.3}}
waves:
  paddle: paddle
  type: piston
  height: 0.02
  period: 1.0
  depth: 0.25
  ramp: 2.0
  absorption: active
damping_zones:
  - {start: 3.031, end: 4.871, strength: 10}
probes:
  - {name: eta_a, type: elevation, x: 0.777}
  - {name: eta_b, type: elevation, x: 1.103}
coupling: {interval_steps: 1, force: pairwise}
output: {particles: false}
