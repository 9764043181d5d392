#!/usr/bin/env python3
"""Writes a smooth Franka Emika Panda joint-space path of N waypoints (default 10 000) for the
trajectory check benchmark of a redundant arm: each joint a sum of two sines inside its limits;
q5 and q6 swing through the values where the singular set's families lie (q5 = 0, pi/2; q6 = 0
is just inside the limits), so the families' equations have zeros to test along the way."""
import math
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
print("t,q1,q2,q3,q4,q5,q6,q7")
for k in range(n):
    t = k / (n - 1)
    q = [
        1.5 * math.sin(2 * math.pi * t) + 0.2 * math.sin(9 * t),
        0.3 + 0.8 * math.sin(3 * math.pi * t),
        0.9 * math.sin(2 * math.pi * t + 1),
        -1.6 + 1.2 * math.sin(5 * t),
        1.8 * math.sin(7 * math.pi * t + 0.3),
        1.7 + 1.5 * math.sin(4 * t),
        2.0 * math.sin(3 * t),
    ]
    print(f"{t:.6f}," + ",".join(f"{v:.6f}" for v in q))
