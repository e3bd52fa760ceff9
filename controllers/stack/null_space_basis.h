#pragma once
// An orthonormal basis of the null space of a (possibly rank-deficient)
// row block, for the stack's elimination of higher-priority optimality rows.

#include <vector>

#include <Eigen/Core>

namespace wbc::controllers {

// The columns of B that are exactly zero (the dofs a Jacobian does not
// depend on) are taken out first: each gives a unit vector of the basis.
// The QR runs on the other n' columns only (B' = B without them, m x n'):
//   N = [N_d  E],  N_d (n x d) zero in the rows of the zero columns,
//   E (n x z) the unit vectors e_c of the z zero columns c, ascending.
// On the n' columns:
// Householder QR with column pivoting of B'^T, stopped at the numerical rank:
//   B^T P = Q [R; 0],  Q = H_0 ... H_{r-1},  H_j = I - tau_j v_j v_j^T,
// where column j is pivoted to the largest remaining column norm and the
// factorisation stops when that norm is <= threshold (so r counts the pivots
// |R_jj| > threshold, as Eigen's ColPivHouseholderQR::rank() with an absolute
// threshold does). The last n - r columns of Q span the orthogonal complement
// of B's row space: N = Q [0; I] (n x (n - r)), N^T N = I, |B N| <= about
// threshold * sqrt(m).
//
// Cost: about 2 m n' r for the QR and 4 n' (n' - r) r for N_d (each
// reflector one matrix-vector product and one rank-1 update of the trailing
// block). For the contact rows of both feet (12 x 35, 18 nonzero columns)
// that is 18-row work instead of 35-row work.
// Allocates only when the sizes (the number of zero columns included)
// differ from those of an earlier call.
class NullSpaceBasis {
 public:
  // B (m x n), m >= 0, n >= 0; threshold >= 0 (absolute, in B's units).
  void Compute(const Eigen::Ref<const Eigen::MatrixXd>& B, double threshold);

  int rank() const { return rank_; }
  // N (n x (n - rank)), orthonormal columns with B N ~ 0.
  const Eigen::MatrixXd& basis() const { return N_; }
  // d: N's first d columns are the dense part N_d, the others unit vectors.
  int dense_columns() const { return dense_; }
  // The z zero columns c of B (ascending): column d + j of N is e_{c_j}.
  const std::vector<int>& zero_columns() const { return zero_; }

 private:
  Eigen::MatrixXd W_;      // (n x m) B^T, then the reflectors below the diagonal
  Eigen::VectorXd tau_;    // (min(m, n))
  Eigen::VectorXd norms_;  // (m) squared norms of the remaining column parts
  Eigen::MatrixXd Nd_;     // (n' x d) the null space of B' (before scattering)
  Eigen::MatrixXd N_;
  std::vector<int> nonzero_, zero_;  // B's columns, nonzero / exactly zero
  int rank_ = 0;
  int dense_ = 0;
};

}  // namespace wbc::controllers
