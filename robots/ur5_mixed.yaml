# Universal Robots UR5 from its URDF (robots/urdf/ur5_robot.urdf, see robots/urdf/README.md),
# with harmonic drives: shoulder lift, elbow and wrist 1 elastic (the three parallel
# horizontal axes, so their motors couple: S_EE full, chains of 8), the other joints rigid.
# Every joint has a rotor (k_r = 100) on the previous link, spinning about the joint axis;
# the wrist 2 and wrist 3 rotors make rigid columns of S that depend on the configuration,
# which is link-side inertia and supported.
# Rotor transverse inertias (about a diameter) are 2/3 of the axial ones: a cylinder as long
# as it is wide (they add to the carrying link; MuJoCo needs them: A + B >= C).
name: ur5
urdf: urdf/ur5_robot.urdf
base: base_link
tip: wrist_3_link
gravity: [0, 0, -9.81]
actuators:
  defaults:
    motor: {rotor_inertia: 3.0e-5, rotor_transverse_inertia: 2e-05, gear_ratio: 100}
  shoulder_pan_joint: {motor: {rotor_inertia: 6.0e-5, rotor_transverse_inertia: 4e-05}}
  shoulder_lift_joint: {elastic: true, stiffness: 3.0e4, motor: {rotor_inertia: 6.0e-5, rotor_transverse_inertia: 4e-05}}
  elbow_joint: {elastic: true, stiffness: 2.0e4, motor: {rotor_inertia: 4.0e-5, rotor_transverse_inertia: 2.67e-05}}
  wrist_1_joint: {elastic: true, stiffness: 1.0e4, motor: {rotor_inertia: 1.5e-5, rotor_transverse_inertia: 1e-05}}
  wrist_2_joint: {motor: {rotor_inertia: 1.2e-5, rotor_transverse_inertia: 8e-06}}
  wrist_3_joint: {motor: {rotor_inertia: 1.0e-5, rotor_transverse_inertia: 6.67e-06}}
controller:
  poles: -15
simulation:
  step: 1e-4
  t_final: 3
trajectory:
  start: [0, -pi/2, pi/2, -pi/2, -pi/2, 0]
  goal: [pi/6, -pi/3, pi/3, -2*pi/3, -pi/2, pi/4]
  duration: 3
