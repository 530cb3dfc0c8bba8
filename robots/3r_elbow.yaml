# Spatial 3R elbow arm (anthropomorphic without wrist), standard DH, gravity along -z0.
# Joint 1 (base yaw) rigid, shoulder and elbow elastic (harmonic drives). The elbow rotor sits
# on the upper arm and spins about the elbow axis, parallel to the shoulder axis, so
# S_EE[shoulder, elbow] != 0: the full construction with chains of 6 is needed.
# Link frames are DH frames i; centres of mass and inertias are written in them. Rotors have a
# transverse inertia (about a diameter) of 2/3 the axial one; the base yaw rotor sits on the
# base, so MuJoCo holds this arm exactly (mixedctl mujoco).
name: elbow3r
kinematics: dh
gravity: [0, 0, -9.81]
joints:
  - name: base
    type: revolute
    elastic: false
    a: 0
    alpha: pi/2
    d: 0.4
    theta: 0
    link:
      mass: 8.0
      com: [0, -0.15, 0]          # the column below frame 1 (y1 points down the column)
      inertia: [0.08, 0.03, 0.08, 0, 0, 0]
    motor: {rotor_mass: 0.0, rotor_inertia: 3.0e-4, rotor_transverse_inertia: 2.0e-4,
            gear_ratio: 100}
  - name: shoulder
    type: revolute
    elastic: true
    stiffness: 8000
    a: 0.45
    alpha: 0
    d: 0
    theta: 0
    link:
      mass: 5.0
      com: [-0.225, 0, 0.02]
      inertia: [0.004, 0.09, 0.09, 0, 0, 0]
    motor: {rotor_mass: 1.2, rotor_inertia: 2.5e-4, rotor_transverse_inertia: 1.7e-4,
            gear_ratio: 100}
  - name: elbow
    type: revolute
    elastic: true
    stiffness: 4000
    a: 0.4
    alpha: 0
    d: 0
    theta: 0
    link:
      mass: 3.0
      com: [-0.2, 0, 0]
      inertia: [0.002, 0.045, 0.045, 0, 0, 0]
    motor: {rotor_mass: 0.9, rotor_inertia: 1.2e-4, rotor_transverse_inertia: 8.0e-5,
            gear_ratio: 100}
controller:
  poles: -10
simulation:
  step: 1e-4
  t_final: 3
  initial_q: [0.05, 0.55, -0.95]
trajectory:
  start: [0, pi/6, -pi/3]
  goal: [pi/3, pi/4, -pi/2]
  duration: 3
