# A youBot-class 5R arm, written for the tests from the published link dimensions and joint
# ranges of the KUKA youBot arm (metres; zero offsets chosen here). Five joints in a 6-D task:
# the Jacobian is 6 x 5, so the singular set is where its rank drops below 5.
name: youBot-class 5R arm
description: five revolute joints, shoulder offset a1, two parallel links, a wrist pitch and roll
source: KUKA youBot arm link lengths (a1 = 33 mm, d1 = 147 mm, a2 = 155 mm, a3 = 135 mm, d5 = 217.5 mm) and joint ranges
convention: standard
parameters: {a1: 0.033, d1: 0.147, a2: 0.155, a3: 0.135, d5: 0.2175}
joints:
  - {type: R, a: a1, d: d1, alpha: pi/2, limits: [-169deg, 169deg]}
  - {type: R, a: a2, limits: [-65deg, 90deg]}
  - {type: R, a: a3, limits: [-151deg, 146deg]}
  - {type: R, theta: pi/2, alpha: pi/2, limits: [-102.5deg, 102.5deg]}
  - {type: R, d: d5, limits: [-167.5deg, 167.5deg]}
task: spatial
