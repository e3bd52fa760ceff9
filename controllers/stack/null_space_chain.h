#pragma once
// The nested null-space bases of a strict-priority stack: the directions each
// level may still move in without changing what the levels above achieved.
//
// With Z_k (nv x n_k) an orthonormal basis of the null space of
// [A_0; ...; A_{k-1}] (the task rows of the levels above k), every
//   x = x_{k-1}* + Z_k y
// keeps A_j x = A_j x_j* for every j < k (x_{k-1}* satisfies them), and is
// the general such x: the null-space method of hierarchical least squares.
// The bases are nested, Z_0 = I and Z_{k+1} = Z_k N_k, N_k the null space of
// A_k Z_k (NullSpaceBasis: a column-pivoting Householder QR stopped at the
// numerical rank, pivots above rank_tolerance times the largest row norm of
// the rows of every level above, as a QR of the stacked rows would count
// them). r_k = nv - n_k is level k's equality rank; n_k = 0 means the level
// is fully determined by the ones above.
//
// Structure kept for speed: the columns of A_0 that are exactly zero (the
// dofs the highest level does not touch, e.g. the arms under the feet
// contacts) give unit vectors e_c of Z_1, Z_1 = [D E]; products with Z_1
// copy columns for E instead of multiplying (Project), and Z_2 = D N_top +
// E N_bottom scatters E's rows.
//
// Allocates only when a level's sizes (rank, zero columns) change.

#include <vector>

#include <Eigen/Core>

#include "controllers/stack/null_space_basis.h"

namespace wbc::controllers {

class NullSpaceChain {
 public:
  explicit NullSpaceChain(int nv) : nv_(nv) {}

  // One more level at the bottom of the chain.
  void AddLevel() { links_.emplace_back(); }

  // Level 0: Z_0 = I, nv free directions.
  void Start();
  // Z_k (k >= 1) from level k - 1: the largest row norm of its task rows
  // A_{k-1} (for the rank threshold) and their projection A_{k-1} Z_{k-1}
  // (m_{k-1} x n_{k-1}). Precondition: Start, then Descend(1 .. k - 1).
  void Descend(int k, double row_norm_above, const Eigen::Ref<const Eigen::MatrixXd>& AZ_above,
               double rank_tolerance);

  // n_k, the directions left to level k.
  int free_directions(int k) const { return links_[k].n; }
  int equality_rank(int k) const { return nv_ - links_[k].n; }
  // Z_k (nv x n_k), k >= 1 (Z_0 = I is not stored).
  const Eigen::MatrixXd& basis(int k) const { return links_[k].Z; }

  // GZ = G Z_k (G: rows x nv; GZ: rows x n_k), k >= 1, unit columns copied.
  void Project(int k, const Eigen::Ref<const Eigen::MatrixXd>& G, Eigen::Ref<Eigen::MatrixXd> GZ) const;

 private:
  struct Link {
    int n = 0;                // n_k
    double row_scale = 0.0;   // the largest row norm of the levels above
    NullSpaceBasis null_space;  // of A_{k-1} Z_{k-1}
    Eigen::MatrixXd Z;        // (nv x n_k)
    int dense = 0;            // Z's first `dense` columns are general, the rest unit vectors (k = 1)
  };
  int nv_;
  std::vector<Link> links_;
};

}  // namespace wbc::controllers
