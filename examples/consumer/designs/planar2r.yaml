name: planar 2R (workcell)
convention: standard
parameters:
  a1: 0.45
  a2: 0.3
joints:
  - {type: R, a: a1, limits: [-170deg, 170deg]}
  - {type: R, a: a2, limits: [-150deg, 150deg]}
task: planar-position
