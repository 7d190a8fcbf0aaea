// Strict task priority by the recursive nullspace formulation (Siciliano & Slotine 1991;
// Baerlocher & Boulic 2004): levels are added highest first; level k with rows R_k
// (r x n) and desired rates x_k (r) adds
//   dq += Rhat_k^+ (x_k - R_k dq),   Rhat_k = R_k N_{k-1},
//   N_k = N_{k-1} - Rhat_k^+ Rhat_k,  N_0 = I,
// with the damped pseudoinverse Rhat^+ = Rhat^T (Rhat Rhat^T + lambda^2 I)^-1 in the solve
// and a tiny kProjLambda in N (optionally the solve's damping, see project). N is never
// formed: applying N_k to a vector subtracts each level's Rhat^+ Rhat in turn, which
// costs O(rows x n) per level. Fixed capacity (kLevels levels of at most MaxRows rows
// over at most MaxVars variables): nothing allocates.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Dense>

namespace sticky::teleop {

template <int MaxRows, int MaxVars>
class PriorityStack {
 public:
  static constexpr int kLevels = 4;
  static constexpr double kProjLambda = 1e-6;  // damping of the projectors N
  using MatH = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, MaxRows, MaxVars>;
  using MatS = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, MaxRows, MaxRows>;
  using VecS = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxRows, 1>;
  using VecQ = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxVars, 1>;

  // Starts over with n free variables; dq (n) is the solution being built.
  void reset(int n) {
    n_ = n;
    levels_ = 0;
  }

  // Applies N (the nullspace projector of the levels so far) to z (n) in place. With
  // damped, each level's projector takes the damping of its solve (what that level gave
  // up near a singularity is left to the levels below); else only kProjLambda.
  template <class V>
  void project(V& z, bool damped = false) const {
    for (int l = 0; l < levels_; ++l) {
      const Level& L = lv_[static_cast<size_t>(l)];
      if (!damped && !L.proj_ready) {  // first use of this level's projector
        L.llt_proj.compute(L.Ap);
        L.proj_ready = true;
      }
      VecS y = damped ? VecS(L.llt.solve(L.H * z)) : VecS(L.llt_proj.solve(L.H * z));
      z.noalias() -= L.H.transpose() * y;
    }
  }

  // Adds a level: rows R (r x n), desired rates x (r), damping lambda. Updates dq (n).
  // With adaptive damping (sigma0 > 0) lambda grows from lambda_min to lambda_max as the
  // smallest singular value of Rhat falls below sigma0 (see IkSettings); the damping used
  // is returned. A level of zero rows, or beyond kLevels, does nothing.
  // damped_nullspace: this level works in the damped nullspace of the levels above (see
  // project).
  template <class MR, class VX, class VQ>
  double add(const Eigen::MatrixBase<MR>& R, const Eigen::MatrixBase<VX>& x, VQ& dq, double lambda_min,
             double lambda_max = 0, double sigma0 = 0, bool damped_nullspace = false) {
    const Eigen::Index r = R.rows();
    if (r == 0 || levels_ >= kLevels) return 0;
    Level& L = lv_[static_cast<size_t>(levels_)];
    if (levels_ == 0) {
      L.H = R;  // N_0 = I
    } else {
      L.H.resize(r, n_);
      for (Eigen::Index i = 0; i < r; ++i) {  // Rhat = R N: N is symmetric, so row by row
        row_ = R.row(i).transpose();
        project(row_, damped_nullspace);
        L.H.row(i) = row_.transpose();
      }
    }
    VecS res = x;
    res.noalias() -= R * dq;
    L.A.resize(r, r);
    L.A.noalias() = L.H * L.H.transpose();
    const double lmin2 = lambda_min * lambda_min;
    L.A.diagonal().array() += lmin2;
    L.llt.compute(L.A);
    double lambda = lambda_min;
    // The projector takes only kProjLambda (N stays close to a true projector, so the
    // levels below do not leak into this one: a lower level's rows that N nearly kills
    // would otherwise be amplified by their own solve back into this level's space).
    // Its factor is taken on first use (project): in a tracking step no level below
    // asks for it.
    L.Ap = L.A;
    L.Ap.diagonal().array() += kProjLambda * kProjLambda - lmin2;
    L.proj_ready = false;
    if (sigma0 > 0 && !aboveSigma0(L.A, lmin2 + sigma0 * sigma0)) {
      // Smallest singular value of Rhat: inverse iteration on A = Rhat Rhat^T + lmin^2 I.
      VecS v = VecS::Constant(r, 1.0 / std::sqrt(static_cast<double>(r)));
      double rho = 0;
      for (int it = 0; it < 6; ++it) {
        v = L.llt.solve(v);
        rho = v.norm();
        if (!(rho > 0) || !std::isfinite(rho)) break;
        v /= rho;
      }
      const double sigma2 = rho > 0 && std::isfinite(rho) ? std::max(0.0, 1.0 / rho - lmin2) : 0.0;
      const double s02 = sigma0 * sigma0;
      if (sigma2 < s02) {
        const double lambda2 = lmin2 + (1.0 - sigma2 / s02) * (lambda_max * lambda_max - lmin2);
        lambda = std::sqrt(lambda2);
        L.A.diagonal().array() += lambda2 - lmin2;
        L.llt.compute(L.A);
      }
    }
    VecS y = L.llt.solve(res);
    dq.noalias() += L.H.transpose() * y;
    ++levels_;
    return lambda;
  }

  int levels() const { return levels_; }

 private:
  // Whether A's smallest eigenvalue is certainly above `floor` (= lmin^2 + sigma0^2),
  // i.e. Rhat's smallest singular value above sigma0, so the damping stays lambda_min:
  // A - (floor + kSigmaSlack) I has a Cholesky factor. Then the inverse iteration would
  // find so too (its estimate of 1 / lambda_min(A) never exceeds the true one), and it
  // is skipped: one factorisation instead of twelve triangular solves, the same result.
  // kSigmaSlack (m^2) covers the factorisation's and the iteration's rounding (~1e-15
  // relative here); a NaN never certifies.
  static constexpr double kSigmaSlack = 1e-9;
  bool aboveSigma0(const MatS& A, double floor) {
    shifted_ = A;
    shifted_.diagonal().array() -= floor + kSigmaSlack;
    llt_check_.compute(shifted_);
    return llt_check_.info() == Eigen::Success && llt_check_.matrixLLT().diagonal().allFinite();
  }

  struct Level {
    MatH H;                 // Rhat (r x n)
    MatS A;                 // Rhat Rhat^T + lambda^2 I
    MatS Ap;                // Rhat Rhat^T + kProjLambda^2 I
    Eigen::LLT<MatS> llt;       // its factor (with the damping of the solve)
    mutable Eigen::LLT<MatS> llt_proj;  // the factor of Ap, for N (taken on first use)
    mutable bool proj_ready = false;     // llt_proj holds the factor of Ap
  };
  std::array<Level, kLevels> lv_;
  MatS shifted_;                    // aboveSigma0's scratch
  Eigen::LLT<MatS> llt_check_;
  VecQ row_;
  int n_ = 0;
  int levels_ = 0;
};

}  // namespace sticky::teleop
