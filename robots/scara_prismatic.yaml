# SCARA (RRPR), standard DH, gravity along -z0. The shoulder is driven through a belt and
# modelled elastic; the other joints are rigid. Joint 3 is the prismatic quill (ball screw:
# gear_ratio in rad/m, theta and stiffness in m and N/m units).
# Rotor transverse inertias (about a diameter) are 2/3 of the axial ones (a cylinder as long as
# it is wide): with every axis vertical they have no effect; MuJoCo needs them.
name: scara4
kinematics: dh
gravity: [0, 0, -9.81]
joints:
  - name: j1
    type: revolute
    elastic: false
    a: 0.35
    alpha: 0
    d: 0.3
    link:
      mass: 6.0
      com: [-0.175, 0, 0]
      inertia: [0.01, 0.07, 0.07, 0, 0, 0]
    motor: {rotor_mass: 0, rotor_inertia: 3.0e-4, rotor_transverse_inertia: 2.00e-04, gear_ratio: 80}
  - name: j2
    type: revolute
    elastic: true
    stiffness: 5000
    a: 0.3
    alpha: pi
    d: 0
    link:
      mass: 4.0
      com: [-0.15, 0, 0]
      inertia: [0.006, 0.035, 0.035, 0, 0, 0]
    motor: {rotor_mass: 1.0, rotor_inertia: 1.5e-4, rotor_transverse_inertia: 1.00e-04, gear_ratio: 80}
  - name: quill
    type: prismatic
    elastic: false
    a: 0
    alpha: 0
    d: 0.1
    theta: 0
    link:
      mass: 1.5
      com: [0, 0, -0.1]
      inertia: [0.006, 0.006, 0.0004, 0, 0, 0]
    motor: {rotor_mass: 0.5, rotor_inertia: 2.0e-5, rotor_transverse_inertia: 1.33e-05, gear_ratio: 2*pi/0.01}
  - name: wrist
    type: revolute
    elastic: false
    a: 0
    alpha: 0
    d: 0.05
    link:
      mass: 0.5
      com: [0, 0, 0.02]
      inertia: [0.0003, 0.0003, 0.0002, 0, 0, 0]
    motor: {rotor_mass: 0.2, rotor_inertia: 1.0e-5, rotor_transverse_inertia: 6.67e-06, gear_ratio: 20}
controller:
  poles: -15
simulation:
  step: 1e-4
  t_final: 2
  initial_q: [0.05, 0.05, 0.01, 0.05]
trajectory:
  start: [0, 0, 0, 0]
  goal: [pi/3, -pi/4, 0.05, pi/2]
  duration: 2
