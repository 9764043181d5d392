name: PPR (Pai & Leu)
description: general PPR arm of Pai & Leu, two prismatic joints then a revolute one, all twists and offsets symbolic
source: Pai & Leu 1992 (IEEE T-RA 8(5)), section 5, Paul's DH convention; parameter values chosen here for numeric checks
convention: standard
parameters:
  theta1: 0
  theta2: 30deg
  alpha1: 60deg
  alpha2: 45deg
  a3: 0.5
joints:
  - {type: P, theta: theta1, alpha: alpha1}
  - {type: P, theta: theta2, alpha: alpha2}
  - {type: R, a: a3}
task: position
