// A damped-least-squares velocity servo on the header `singscope codegen puma560` writes: every
// cycle reads J(q) and the distances d_i = |s_i| / |grad s_i| to the singularity functions, damps
// the inverse as the arm nears a singularity, and pushes along grad s_i to leave it.
//
//   q' = J^T (J J^T + lambda^2 I)^-1 v  +  k_escape * max(0, d0 - d_i) * sign(s_i) grad s_i / |grad
//   s_i| lambda^2 = lambda_max^2 (1 - (d / d0)^2) when d = min_i d_i < d0, else 0
//
// (the damping law of Nakamura & Hanafusa and Chiaverini, driven by the joint-space distance d
// instead of sigma_min: d is in radians, so d0 is a joint-space margin one can reason about).
// The commanded tool velocity drives the wrist through its singularity q5 = 0; the program
// runs the loop with and without damping and prints what each did. Exit 0 when the damped loop
// stayed out of the singular set with joint speeds under half the undamped loop's.
#include <cmath>
#include <cstdio>

#include "puma560_generated.hpp"

namespace arm = puma560_generated;

namespace {

constexpr int n = arm::kJoints, m = arm::kRows, f = arm::kFunctions;

// Solves A x = b for a symmetric positive definite m x m A (Cholesky), in place in b.
bool solve_spd(double A[m * m], double b[m]) {
  for (int j = 0; j < m; ++j) {
    double d = A[j * m + j];
    for (int k = 0; k < j; ++k) d -= A[j * m + k] * A[j * m + k];
    if (!(d > 0)) return false;
    A[j * m + j] = std::sqrt(d);
    for (int i = j + 1; i < m; ++i) {
      double s = A[i * m + j];
      for (int k = 0; k < j; ++k) s -= A[i * m + k] * A[j * m + k];
      A[i * m + j] = s / A[j * m + j];
    }
  }
  for (int i = 0; i < m; ++i) {  // L y = b
    for (int k = 0; k < i; ++k) b[i] -= A[i * m + k] * b[k];
    b[i] /= A[i * m + i];
  }
  for (int i = m - 1; i >= 0; --i) {  // L^T x = y
    for (int k = i + 1; k < m; ++k) b[i] -= A[k * m + i] * b[k];
    b[i] /= A[i * m + i];
  }
  return true;
}

struct Result {
  double max_speed = 0, min_distance = 1e9, final_q5 = 0;
  bool failed = false;
};

Result run(bool damped) {
  const double dt = 0.002, d0 = 0.1, lambda_max = 0.08, k_escape = 10.0;
  double q[n] = {0.3, 0.6, -0.4, 0.5, 0.5, 0.2};
  // The commanded twist: the wrist centre still, the tool turning about axis 5 (towards q5 = 0)
  // and, slowly, about axis4 x axis5: the direction the wrist loses at q5 = 0, where axes 4 and 6
  // line up. The angular rows of column j of J are joint j's axis.
  double J[m * n], s[f], g[f * n], d[f];
  arm::jacobian(q, J);
  const double z4[3] = {J[3 * n + 3], J[4 * n + 3], J[5 * n + 3]},
               z5[3] = {J[3 * n + 4], J[4 * n + 4], J[5 * n + 4]};
  const double lost[3] = {z4[1] * z5[2] - z4[2] * z5[1], z4[2] * z5[0] - z4[0] * z5[2],
                          z4[0] * z5[1] - z4[1] * z5[0]};
  double v[m] = {0, 0, 0, 0, 0, 0};
  for (int r = 0; r < 3; ++r) v[3 + r] = -0.5 * z5[r] + 0.05 * lost[r];
  Result out;
  for (int step = 0; step < 1500; ++step) {
    arm::evaluate(q, J, s, g, d);
    int nearest = 0;
    for (int i = 1; i < f; ++i)
      if (d[i] < d[nearest]) nearest = i;
    const double dist = d[nearest];
    if (dist < out.min_distance) out.min_distance = dist;
    const double lambda2 =
        damped && dist < d0 ? lambda_max * lambda_max * (1 - (dist / d0) * (dist / d0)) : 0.0;
    double A[m * m], y[m];
    for (int i = 0; i < m; ++i) {
      for (int k = 0; k < m; ++k) {
        double a = 0;
        for (int j = 0; j < n; ++j) a += J[i * n + j] * J[k * n + j];
        A[i * m + k] = a + (i == k ? lambda2 : 0.0);
      }
      y[i] = v[i];
    }
    double qdot[n] = {0};
    if (solve_spd(A, y)) {
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < m; ++i) qdot[j] += J[i * n + j] * y[i];
    } else {
      out.failed = true;  // J J^T singular and no damping: the undamped servo has no answer here
      break;
    }
    if (damped && dist < d0) {  // leave along grad s_i (its sign points to where |s_i| grows)
      double norm = 0;
      for (int j = 0; j < n; ++j) norm += g[nearest * n + j] * g[nearest * n + j];
      norm = std::sqrt(norm);
      const double sign = s[nearest] >= 0 ? 1.0 : -1.0;
      if (norm > 0)
        for (int j = 0; j < n; ++j)
          qdot[j] += k_escape * (d0 - dist) * sign * g[nearest * n + j] / norm;
    }
    double speed = 0;
    for (int j = 0; j < n; ++j) speed = std::fmax(speed, std::fabs(qdot[j]));
    if (!std::isfinite(speed)) {
      out.failed = true;
      break;
    }
    out.max_speed = std::fmax(out.max_speed, speed);
    for (int j = 0; j < n; ++j) q[j] += dt * qdot[j];
  }
  out.final_q5 = q[4];
  return out;
}

}  // namespace

int main() {
  std::printf("%s: damped-least-squares servo driving the wrist towards %s = 0\n", "PUMA 560",
              arm::kFunctionNames[2]);
  const Result plain = run(false), damped = run(true);
  std::printf("undamped: max joint speed %.3g rad/s, closest distance %.3g rad%s\n",
              plain.max_speed, plain.min_distance,
              plain.failed ? " (stopped: J J^T singular or speeds not finite)" : "");
  std::printf("damped:   max joint speed %.3g rad/s, closest distance %.3g rad, final q5 %.3f\n",
              damped.max_speed, damped.min_distance, damped.final_q5);
  // The damped loop stays on this side of the singular set (q5 > 0) at a fraction of the speed.
  return !damped.failed && damped.max_speed < 0.5 * plain.max_speed && damped.final_q5 > 0 ? 0 : 1;
}
