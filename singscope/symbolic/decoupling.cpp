#include "singscope/symbolic/decoupling.hpp"

#include "singscope/symbolic/jacobian.hpp"

namespace singscope::symbolic {

using GiNaC::ex;

namespace {

std::vector<int> first_joints(int n) {
  std::vector<int> out(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) out[static_cast<std::size_t>(j)] = j;
  return out;
}

}  // namespace

std::vector<SubManipulator> genericity_parts(const Kinematics& kin, const DeterminantAnalysis& det,
                                             const TrigRing& ring) {
  if (!det.square || det.degenerate) return {};
  const int n = static_cast<int>(kin.chain().size());
  if (n == 3 && det.rows.size() == 3) {
    const auto J = geometric_jacobian(kin, 0);
    return {{GenericityPart::whole_arm,
             det.rows,
             {0, 1, 2},
             select_rows(J, det.rows),
             det.determinant}};
  }
  if (n == 6 && det.rows.size() == 6 && det.wrist_frame) {
    // About the wrist centre the upper-right block vanishes: J = [A 0; C D].
    const auto J = geometric_jacobian(kin, det.frame, det.wrist_frame);
    ExMatrix A(3, std::vector<ex>(3)), D(3, std::vector<ex>(3));
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c) {
        A[r][c] = J.m[r][c];
        D[r][c] = J.m[r + 3][c + 3];
      }
    const ex dA = determinant(A, ring), dD = determinant(D, ring);
    if (ring.normal_form(dA * dD - det.determinant).is_zero()) {
      using enum TaskRow;
      return {{GenericityPart::positioning, {vx, vy, vz}, {0, 1, 2}, A, dA},
              {GenericityPart::orienting, {wx, wy, wz}, {3, 4, 5}, D, dD}};
    }
  }
  // The determinant's own J: same rank everywhere and same det as the base frame's (whole
  // blocks of rows), with far smaller entries for an arm without structure.
  return {{GenericityPart::whole_arm_corank1, det.rows, first_joints(n), det.jacobian,
           det.determinant}};
}

}  // namespace singscope::symbolic
