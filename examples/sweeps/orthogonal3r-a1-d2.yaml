# Where is the orthogonal 3R arm generic? Vary the first link length a1 and the offset d2 on a
# 5 x 5 grid (25 design points); a2 = 2 and a3 = 3/2 keep the built-in arm's values.
# Run:  singscope sweep orthogonal3r-a1-d2.yaml -o points.jsonl
#       singscope sweep --merge points.jsonl
robot: orthogonal3r
parameters:
  a1: {grid: [0, 2, 5]}        # 0, 1/2, 1, 3/2, 2
  d2: {values: [0, 0.25, 0.5, 1, 2]}
options: {numeric: false}
