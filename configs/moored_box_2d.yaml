# A 2D box of density 500 (0.2 m x 0.1 m) floating in water 0.35 m deep,
# held by two taut bilinear mooring lines from the tank floor to its lower
# corners, in waves from a piston paddle (a prescribed sinusoid) at the left.
# The lines (0.3354 m from anchor to fairlead, rest length 0.3194 m) start
# stretched 0.016 m, past d1 = 0.01 m; the box settles about 3.5 mm below
# its free-floating draft with the lines stretched 0.013 m (3.9 N each),
# then surges and heaves against them in the waves. moorings.csv has tension,
# stretch and force of each line at the probe interval.
name: moored_box_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 6.0, output_interval: 0.05, probe_interval: 0.005}
fluid:
  density: 1000
  dp: 0.01
  sound_speed: 20          # 10 sqrt(g H) for H = 0.35 m, above 10x the paddle and orbital speeds
  blocks:
    - box: {min: [0.1, 0.0], max: [2.5, 0.35]}   # from the paddle's face: no water trapped behind it
domain:
  tank: {min: [0.0, 0.0], max: [2.5, 0.6], open_top: true}
scheme:
  preset: modern
bodies:
  - name: paddle
    shape: {type: box, size: [0.04, 0.5]}
    position: [0.08, 0.25]
    density: 1000
    motion: prescribed
    prescribed: {type: sinusoid, amplitude: [0.03, 0.0], period: 1.2}
  - name: box
    shape: {type: box, size: [0.2, 0.1]}
    position: [1.4, 0.35]   # its free-floating equilibrium (draft 0.05 m)
    density: 500
    motion: free
    contact: {restitution: 0.2, friction: 0.5}
moorings:
  - {name: line_left, body: box, anchor: [1.15, 0.0], fairlead: [-0.1, -0.05], law: bilinear,
     k1: 100, k2: 1000, d1: 0.01, rest_length: 0.3194, damping: 2}
  - {name: line_right, body: box, anchor: [1.65, 0.0], fairlead: [0.1, -0.05], law: bilinear,
     k1: 100, k2: 1000, d1: 0.01, rest_length: 0.3194, damping: 2}
coupling: {interval_steps: 1, force: pairwise}
probes:
  - {name: eta_paddle, type: elevation, x: 0.5}
  - {name: eta_box, type: elevation, x: 1.1}
  - {name: kinetic_energy, type: kinetic_energy}
output: {particles: true, fields: [velocity, pressure, kind, body]}
