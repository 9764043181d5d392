# 1000 design points of the orthogonal 3R arm (a 40 x 25 grid of a1 and d2), the throughput
# benchmark of BENCHMARKS.md: singscope sweep orthogonal3r-1000.yaml --quiet -o points.jsonl
robot: orthogonal3r
parameters:
  a1: {grid: [0, 2, 40]}
  d2: {grid: [0, 2, 25]}
options: {numeric: false}
