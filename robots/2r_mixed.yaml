# The 2R planar arm of Section 4 of the paper: joint 1 rigid, joint 2 elastic, horizontal plane.
# Thin cylindrical links, l = 0.5 m, r = 0.05 m, uniform masses; Izz = m l^2/12 + m r^2/4.
name: arm2r
description: Paper Section 4 arm (De Luca, mixed rigid/elastic joints)
kinematics: planar
gravity: [0, 0, 0]
model: complete
joints:
  - name: shoulder
    type: revolute
    elastic: false
    length: 0.5
    link:
      mass: 10
      com: [0.25, 0]
      inertia: 10*0.5**2/12 + 10*0.05**2/4
    motor:
      rotor_inertia: 0.5      # J_m1, on the base
      rotor_transverse_inertia: 0.3   # about a diameter (no effect in the plane; MuJoCo)
      gear_ratio: 1
  - name: elbow
    type: revolute
    elastic: true
    stiffness: 1000
    length: 0.5
    link:
      mass: 5
      com: [0.25, 0]
      inertia: 5*0.5**2/12 + 5*0.05**2/4
    motor:
      rotor_mass: 0.5         # m_m2, at the elbow on link 1
      rotor_inertia: 0.5      # J_m2
      rotor_transverse_inertia: 0.3
      gear_ratio: 1
controller:
  poles: -12
simulation:
  step: 1e-4
  t_final: 10
  initial_q: [pi/12, pi/12]
trajectory:
  start: [0, 0]
  goal: [pi/2, pi/2]
  duration: 10
