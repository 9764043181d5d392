name: elbow RRR (workcell)
convention: standard
parameters:
  d1: 0.4
  a2: 0.6
  a3: 0.5
joints:
  - {type: R, d: d1, alpha: pi/2}
  - {type: R, a: a2}
  - {type: R, a: a3}
task: position
