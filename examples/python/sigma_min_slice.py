"""sigma_min / sigma_max of the PUMA 560's positioning Jacobian over the (q2, q3) slice, drawn with
matplotlib from the singscope Python module, with the exact singular curves on top.

    PYTHONPATH=build/python python3 examples/python/sigma_min_slice.py [OUT.png]

The heat map is numeric (jacobian(): one batched call for the whole grid, NumPy's SVD); the curves
are the zero sets of the exact factors that analyze() reports for the slice's joints, evaluated
on the same grid, so the picture shows the exact answer and the sampled one side by side.
"""
import math
import re
import sys

import matplotlib

matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt
import numpy as np

import singscope

ROBOT = "puma560"
N = 241  # grid points per axis


def factor_values(expression, q2, q3, parameters):
    """A factor of the report (DH expression syntax, compound angles like cos(q2+q3)) on the grid."""
    text = expression.replace("^", "**")
    text = re.sub(r"\b(sin|cos|sqrt)\(", r"np.\1(", text)
    return eval(text, {"np": np}, {"q2": q2, "q3": q3, **parameters})


def main(out="sigma_min_slice.png"):
    report = singscope.analyze(ROBOT, numeric=False)
    parameters = {name: eval(value.replace("^", "**")) for name, value in
                  vars(report.manipulator.parameters).items()}
    q2, q3 = np.meshgrid(np.linspace(-math.pi, math.pi, N), np.linspace(-math.pi, math.pi, N))
    q = np.zeros((N * N, 6))
    q[:, 1], q[:, 2] = q2.ravel(), q3.ravel()
    J = singscope.jacobian(ROBOT, q, task="position")  # (N*N, 3, 6): the end point is the wrist centre
    s = np.linalg.svd(J[:, :, :3], compute_uv=False)    # the positioning joints q1 q2 q3
    ratio = (s[:, -1] / s[:, 0]).reshape(N, N)

    fig, ax = plt.subplots(figsize=(6.4, 5.4))
    # Clipped at 1e-4: the bands around the singular curves are what the eye should find.
    image = ax.pcolormesh(q2, q3, np.log10(np.maximum(ratio, 1e-4)), shading="auto", cmap="viridis")
    fig.colorbar(image, label="log10 sigma_min / sigma_max (q1 = q4 = q5 = q6 = 0)")
    curves = []
    for f in report.determinant.factors:
        if set(f.variables) <= {"q2", "q3"}:
            ax.contour(q2, q3, factor_values(f.expression, q2, q3, parameters), levels=[0], colors="white")
            curves.append(f.expression)
    ax.set_xlabel("q2 (rad)")
    ax.set_ylabel("q3 (rad)")
    ax.set_title(ROBOT + ": singular curves " + ", ".join(curves) + " = 0", fontsize=8)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    values = [factor_values(f.expression, q2, q3, parameters) for f in report.determinant.factors
              if set(f.variables) <= {"q2", "q3"}]
    return ratio, curves, values


if __name__ == "__main__":
    ratio, curves, _ = main(*sys.argv[1:])
    print(f"smallest sigma_min/sigma_max {ratio.min():.3g}; exact curves: {'; '.join(curves)}")
