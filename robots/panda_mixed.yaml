# Franka Emika Panda from its URDF (robots/urdf/panda.urdf, see robots/urdf/README.md) up to
# the flange (panda_link8, merged into link 7), joints 1 and 2 elastic (their axes are
# perpendicular: S_12 = 0, no coupling, chains of 4), joints 3-7 rigid. Every joint has a
# rotor (k_r = 100); the rotors of joints 3-7 make configuration-dependent rigid columns of S.
# Rotor transverse inertias (about a diameter) are 2/3 of the axial ones: a cylinder as long
# as it is wide (they add to the carrying link; MuJoCo needs them: A + B >= C).
name: panda
urdf: urdf/panda.urdf
base: panda_link0
tip: panda_link8
gravity: [0, 0, -9.81]
actuators:
  defaults:
    motor: {rotor_inertia: 2.0e-5, rotor_transverse_inertia: 1.33e-05, gear_ratio: 100}
  panda_joint1: {elastic: true, stiffness: 1.5e4, motor: {rotor_inertia: 8.0e-5, rotor_transverse_inertia: 5.33e-05}}
  panda_joint2: {elastic: true, stiffness: 1.5e4, motor: {rotor_inertia: 8.0e-5, rotor_transverse_inertia: 5.33e-05}}
  panda_joint3: {motor: {rotor_inertia: 5.0e-5, rotor_transverse_inertia: 3.33e-05}}
  panda_joint4: {motor: {rotor_inertia: 5.0e-5, rotor_transverse_inertia: 3.33e-05}}
  panda_joint5: {}
  panda_joint6: {}
  panda_joint7: {}
controller:
  poles: -15
simulation:
  step: 1e-4
  t_final: 3
trajectory:
  start: [0, -pi/4, 0, -3*pi/4, 0, pi/2, pi/4]
  goal: [pi/4, -pi/6, pi/8, -pi/2, pi/8, 2*pi/3, pi/3]
  duration: 3
