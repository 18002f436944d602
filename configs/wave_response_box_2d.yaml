# Response in waves (issue 13, item 4): the section of radiation_box_2d.yaml
# (beam 0.2 m, draft 0.1 m, B/T = 2) floating freely in regular waves from a
# piston flume with active absorption, held in sway by a linear spring at its
# centre of gravity (k = 20 N/m per m, sway period about 10 s). The box is
# 0.2 m x 0.2 m, density 500 (20 kg/m: it floats at half its height); its
# mass sits low (centre of gravity 0.035 m below the box centre, as a lower
# half of density 850 under an upper one of 150; roll inertia about G
# 0.109 kg m^2/m), so that it is stable in roll (GM = 0.018 m). Linear theory
# (tools/radiation.py --zg -0.035 --inertia 0.109 --spring 20) puts heave
# resonance near T = 0.9 s and roll resonance near 1.2 s. Here T = 1.2 s,
# H = 0.02 m in h = 0.25 m (L = 1.660 m, kh = 0.95); the box stands 1.5 L
# from the paddle's face, a damping zone one wavelength long 0.3 m past it,
# probes 0.5 L and 0.75 L from the paddle (incident and reflected waves,
# Goda & Suzuki). `tools/response_sph.py sweep` runs other periods with
# --set (flume, probes and timing scale with the wavelength) and compares the
# heave and roll amplitudes per wave amplitude with linear theory.
# dp = 0.025: 8 particles per beam, 4 per draft, 66 per wavelength here, 10
# per depth (the depth must be a whole number of dp: at dp 0.02 the lattice
# would fill 13 layers, 0.26 m).
name: wave_response_box_2d
dimension: 2
gravity: [0, -9.81]
time: {end: 13.2, output_interval: 13.2, probe_interval: 0.024}
fluid:
  density: 1000
  dp: 0.025
  sound_speed: 15.7        # 10 sqrt(g h)
  blocks:
    - box: {min: [0.125, 0.0], max: [4.724, 0.25]}   # from the paddle's face
domain:
  tank: {min: [0.0, 0.0], max: [4.724, 0.45], open_top: true}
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
    position: [2.614, 0.215] # the centre of mass: the box centre on the still-water line
    density: 500
    motion: free
    dofs: [x, z, ry]
moorings:
  - {name: sway_spring, body: box, anchor: [1.614, 0.215], fairlead: [0, -0.035], law: linear,
     k1: 20, rest_length: 1.0, two_sided: true}
waves:
  paddle: paddle
  type: piston
  height: 0.02
  period: 1.2
  depth: 0.25
  ramp: 2.4
  absorption: active
damping_zones:
  - {start: 3.014, end: 4.674, strength: 8.4}
probes:
  - {name: eta_a, type: elevation, x: 0.955}
  - {name: eta_b, type: elevation, x: 1.370}
coupling: {interval_steps: 1, force: pairwise}
output: {particles: false}
