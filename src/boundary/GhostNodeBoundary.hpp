#pragma once
// Ghost-node dynamic boundary (English et al. 2022, "Modified dynamic boundary conditions
// (mDBC) for general-purpose SPH", Comp. Part. Mech. 9): boundary particle k, with v_k the
// vector to its wall's surface (setupCase: toWallX/Y/Z), takes its density from the fluid at
// its mirror g = r_k + 2 v_k. With dr_j = g - r_j, W_j = W(|dr_j|), G_j = grad_g W_j, the
// first-order (linearly consistent) interpolation solves
//   [ sum V_j W_j    sum V_j W_j dr_j^T   ] [  rho_g      ]   [ sum m_j W_j ]
//   [ sum V_j G_j    sum V_j G_j dr_j^T   ] [ -grad rho_g ] = [ sum m_j G_j ]
// and extrapolates back: rho_k = rho_g + (r_k - g) . grad rho_g. Where |det| is below a
// threshold (few fluid neighbours, a free surface): Shepard, rho_g = sum m_j W_j / sum V_j W_j.
// No fluid: rho0. The wall's velocity is its own (the paper's "DBC vel = 0" mode); its
// density is not integrated (the continuity rate is 0) and, as the integrator does for every
// wall, not below rho0, so a wall never pulls fluid.
#include <Eigen/Dense>
#include <cmath>

namespace sph {

template <int Dim>
struct GhostNodeMoments {
  static constexpr int N = Dim + 1;  // (rho, grad rho in x, [y,] z)
  Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Zero();
  Eigen::Matrix<double, N, 1> b = Eigen::Matrix<double, N, 1>::Zero();

  // One fluid neighbour: dr = g - r_j (Dim components: x, [y,] z), kernel W and gradFactor F
  // (grad_g W = F dr), volume V = m / rho.
  void add(const double* dr, double W, double F, double m, double V) {
    Eigen::Matrix<double, N, 1> u;  // (W, F dr)
    u[0] = W;
    for (int a = 0; a < Dim; ++a) u[a + 1] = F * dr[a];
    Eigen::Matrix<double, N, 1> d;  // (1, dr)
    d[0] = 1;
    for (int a = 0; a < Dim; ++a) d[a + 1] = dr[a];
    A.noalias() += V * u * d.transpose();
    b.noalias() += m * u;
  }

  // rho at the boundary particle, offset back = r_k - g (Dim components).
  double density(const double* back, double rho0, double minDeterminant) const {
    if (!(A(0, 0) > 0)) return rho0;
    // LU, not A.inverse() * b: with Eigen 3.4.0 in the pair loops' translation unit (AVX-512,
    // prefer-vector-width=512) that product came out wrong for 4 x 4 (session 19).
    const Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu(A);
    const double det = lu.determinant();
    if (std::abs(det) >= minDeterminant) {
      const Eigen::Matrix<double, N, 1> x = lu.solve(b);
      double rho = x[0];
      for (int a = 0; a < Dim; ++a) rho -= x[a + 1] * back[a];  // x[a+1] = -d rho/dx_a
      if (std::isfinite(rho)) return rho;
    }
    return b[0] / A(0, 0);
  }
};

}  // namespace sph
