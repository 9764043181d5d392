# The RRP arm of rrp-family.yaml over a 5 x 5 grid of a1 and a2; its map shows the exact curves
# of the family analysis (a2 = 0 non-generic, a1 = 0 degenerate) over the sampled verdicts.
# Run:  singscope sweep rrp-a1-a2.yaml -o points.jsonl
#       singscope sweep rrp-a1-a2.yaml --merge points.jsonl --map map.svg
robot: rrp-family.yaml
parameters:
  a1: {grid: [-1, 1, 5]}
  a2: {grid: [-1, 1, 5]}
options: {numeric: false}
