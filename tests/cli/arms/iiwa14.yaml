# A KUKA LBR iiwa 14 R820-class 7R arm (S-R-S: shoulder and wrist spherical), written for the
# tests from the published link lengths (metres) and joint ranges; standard DH with zero offsets
# chosen here. The Jacobian is 6 x 7: the singular set is where its rank drops below 6.
name: LBR iiwa 14 R820
description: seven revolute joints, spherical shoulder (q1-q3) and wrist (q5-q7), elbow q4
source: KUKA LBR iiwa 14 R820 link lengths (d1 = 360 mm, d3 = 420 mm, d5 = 400 mm, d7 = 126 mm) and joint ranges
convention: standard
parameters: {d1: 0.36, d3: 0.42, d5: 0.4, d7: 0.126}
joints:
  - {type: R, d: d1, alpha: -pi/2, limits: [-170deg, 170deg]}
  - {type: R, alpha: pi/2, limits: [-120deg, 120deg]}
  - {type: R, d: d3, alpha: pi/2, limits: [-170deg, 170deg]}
  - {type: R, alpha: -pi/2, limits: [-120deg, 120deg]}
  - {type: R, d: d5, alpha: -pi/2, limits: [-170deg, 170deg]}
  - {type: R, alpha: pi/2, limits: [-120deg, 120deg]}
  - {type: R, d: d7, limits: [-175deg, 175deg]}
task: spatial
