kind: parallel
name: broken
platform: spherical
limbs:
  - {actuator: Q, base: [0, 0], platform: [0, 0, 1], limits: [1]}
  - {actuator: P, base: [0, 0, 0], arm: [1, 0, 0], platform: [0, 0, 0], limits: [0.2, 1.4]}
