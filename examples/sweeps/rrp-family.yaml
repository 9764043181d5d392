# An RRP arm whose family is conditional: non-generic exactly when a2 = 0, degenerate when
# a1 = 0 (the twist alpha2 = atan(3/4) keeps its value). The arm of rrp-a1-a2.yaml.
name: RRP with twist atan(3/4)
convention: standard
parameters: {a1: 1, a2: 1/2, alpha2: atan(3/4)}
joints:
  - {type: R, a: a1}
  - {type: R, a: a2, alpha: alpha2}
  - {type: P}
