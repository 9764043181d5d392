kind: parallel
name: planar 3-RRR
platform: planar
parameters: {L: 0.5, r: ~}
limbs:
  - {actuator: R, name: t1, base: [0, 0, 0], axis: [0, 0, 1], arm: [0.4, 0, 0], length: L, platform: [0, 0, 0], limits: [-pi, pi]}
  - {actuator: R, base: [1, 0, 0], axis: [0, 0, 1], arm: [0.4, 0, 0], length: L, platform: [r, 0, 0], limits: [-90deg, 90deg]}
  - {actuator: R, base: [0.5, 0.9, 0], axis: [0, 0, -1], arm: [0, 0.4, 0], length: 1/2, platform: [0.2, 0.3, 0], limits: [-1, 1]}
