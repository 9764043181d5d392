#!/usr/bin/env python3
"""Writes a smooth PUMA 560 joint-space path of N waypoints (default 10 000) for the trajectory
check benchmark: each joint a sum of two sines inside its limits; joint 5 swings through 0 (the
wrist singularity) a few times, so the check has crossings to certify."""
import math
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
print("t,q1,q2,q3,q4,q5,q6")
for k in range(n):
    t = k / (n - 1)
    q = [
        1.2 * math.sin(2 * math.pi * t) + 0.2 * math.sin(9 * t),
        0.6 + 0.5 * math.sin(3 * math.pi * t),
        -0.4 + 0.6 * math.sin(2 * math.pi * t + 1),
        0.8 * math.sin(5 * t),
        0.9 * math.sin(7 * math.pi * t + 0.3),
        2.0 * math.sin(4 * t),
    ]
    print(f"{t:.6f}," + ",".join(f"{v:.6f}" for v in q))
