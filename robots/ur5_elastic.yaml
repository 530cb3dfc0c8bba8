# Universal Robots UR5 from its URDF (robots/urdf/ur5_robot.urdf), every joint elastic
# (harmonic drives, k_r = 100, rotors on the previous link spinning about the joint axis).
# The wrist rotors' couplings S(q) depend on the configuration (beyond the paper's constant S;
# docs/varying_couplings.md): f_E orders r = [2, 2, 4, 6, 7, 8], chains of 10, P = 36.
# Rotor transverse inertias (about a diameter) are 2/3 of the axial ones: a cylinder as long
# as it is wide. Every rotor is its own body in MuJoCo: it holds this arm exactly.
name: ur5_elastic
urdf: urdf/ur5_robot.urdf
base: base_link
tip: wrist_3_link
gravity: [0, 0, -9.81]
actuators:
  defaults:
    motor: {rotor_inertia: 3.0e-5, rotor_transverse_inertia: 2e-05, gear_ratio: 100}
  shoulder_pan_joint: {elastic: true, stiffness: 3.0e4, motor: {rotor_inertia: 6.0e-5, rotor_transverse_inertia: 4e-05}}
  shoulder_lift_joint: {elastic: true, stiffness: 3.0e4, motor: {rotor_inertia: 6.0e-5, rotor_transverse_inertia: 4e-05}}
  elbow_joint: {elastic: true, stiffness: 2.0e4, motor: {rotor_inertia: 4.0e-5, rotor_transverse_inertia: 2.67e-05}}
  wrist_1_joint: {elastic: true, stiffness: 1.0e4, motor: {rotor_inertia: 1.5e-5, rotor_transverse_inertia: 1e-05}}
  wrist_2_joint: {elastic: true, stiffness: 5.0e3, motor: {rotor_inertia: 1.2e-5, rotor_transverse_inertia: 8e-06}}
  wrist_3_joint: {elastic: true, stiffness: 5.0e3, motor: {rotor_inertia: 1.0e-5, rotor_transverse_inertia: 6.67e-06}}
controller:
  poles: -15
simulation:
  step: 1e-4
  t_final: 3
trajectory:
  start: [0, -pi/2, pi/2, -pi/2, -pi/2, 0]
  goal: [pi/6, -pi/3, pi/3, -2*pi/3, -pi/2, pi/4]
  duration: 3
