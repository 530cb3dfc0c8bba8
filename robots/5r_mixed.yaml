# Planar 5R arm of the paper's example (Section 2): joints 1 and 4 rigid, joints 2, 3, 5
# elastic. Plausible data for a small belt/harmonic-drive arm in the horizontal plane. Every
# motor sits on the previous link with a nonzero rotor inertia, so every S entry of the
# paper's 5R inertia matrix is nonzero (and S_EE has all upper entries nonzero).
# Rotor transverse inertias (about a diameter) are 2/3 of the axial ones (a cylinder as long as
# it is wide): in the plane they have no effect; MuJoCo needs them (mixedctl mujoco).
name: arm5r
kinematics: planar
gravity: [0, 0, 0]
joints:
  - name: j1
    type: revolute
    elastic: false
    length: 0.4
    link: {mass: 6.0, com: [0.2, 0], inertia: 6.0*0.4**2/12}
    motor: {rotor_mass: 0.0, rotor_inertia: 2.0e-4, rotor_transverse_inertia: 1.33e-04, gear_ratio: 50}
  - name: j2
    type: revolute
    elastic: true
    stiffness: 3000
    length: 0.35
    link: {mass: 4.0, com: [0.175, 0.01], inertia: 4.0*0.35**2/12}
    motor: {rotor_mass: 0.8, rotor_inertia: 1.5e-4, rotor_transverse_inertia: 1.00e-04, gear_ratio: 50}
  - name: j3
    type: revolute
    elastic: true
    stiffness: 2000
    length: 0.3
    link: {mass: 3.0, com: [0.15, 0], inertia: 3.0*0.3**2/12}
    motor: {rotor_mass: 0.6, rotor_inertia: 1.0e-4, rotor_transverse_inertia: 6.67e-05, gear_ratio: 50}
  - name: j4
    type: revolute
    elastic: false
    length: 0.25
    link: {mass: 2.0, com: [0.12, -0.01], inertia: 2.0*0.25**2/12}
    motor: {rotor_mass: 0.4, rotor_inertia: 6.0e-5, rotor_transverse_inertia: 4.00e-05, gear_ratio: 60}
  - name: j5
    type: revolute
    elastic: true
    stiffness: 800
    length: 0.2
    link: {mass: 1.0, com: [0.1, 0], inertia: 1.0*0.2**2/12}
    motor: {rotor_mass: 0.3, rotor_inertia: 4.0e-5, rotor_transverse_inertia: 2.67e-05, gear_ratio: 60}
controller:
  poles: -10
simulation:
  step: 1e-4
  t_final: 4
  initial_q: [0.05, -0.05, 0.05, -0.05, 0.05]
trajectory:
  start: [0, 0, 0, 0, 0]
  goal: [pi/4, -pi/6, pi/6, pi/4, -pi/6]
  duration: 4
