#include "controllers/stack/null_space_chain.h"

#include <algorithm>

namespace wbc::controllers {

void NullSpaceChain::Start() {
  links_[0].n = nv_;
  links_[0].row_scale = 0.0;
}

void NullSpaceChain::Descend(int k, double row_norm_above,
                             const Eigen::Ref<const Eigen::MatrixXd>& AZ_above,
                             double rank_tolerance) {
  const Link& up = links_[k - 1];
  Link& link = links_[k];
  link.row_scale = std::max(up.row_scale, row_norm_above);
  if (up.n == 0) {
    link.n = 0;
    return;
  }
  link.null_space.Compute(AZ_above, rank_tolerance * link.row_scale);
  link.n = up.n - link.null_space.rank();
  link.dense = link.n;
  if (link.n == 0) return;
  const Eigen::MatrixXd& N = link.null_space.basis();
  if (k == 1) {
    // Z_0 = I: Z_1 = N = [N_d E], E the unit vectors of A_0's zero columns.
    link.Z = N;
    link.dense = link.null_space.dense_columns();
    return;
  }
  // Z_k = Z_{k-1} N with Z_{k-1} = [D E]: D N_top + E N_bottom, E's rows
  // scattered.
  link.Z.resize(nv_, link.n);
  link.Z.noalias() = up.Z.leftCols(up.dense) * N.topRows(up.dense);
  if (k - 1 == 1) {
    const std::vector<int>& unit = up.null_space.zero_columns();
    for (int j = 0; j < static_cast<int>(unit.size()); ++j) {
      link.Z.row(unit[j]) += N.row(up.dense + j);
    }
  }
}

void NullSpaceChain::Project(int k, const Eigen::Ref<const Eigen::MatrixXd>& G,
                             Eigen::Ref<Eigen::MatrixXd> GZ) const {
  const Link& link = links_[k];
  GZ.leftCols(link.dense).noalias() = G * link.Z.leftCols(link.dense);
  const std::vector<int>& unit = link.null_space.zero_columns();
  for (int j = 0; j < link.n - link.dense; ++j) GZ.col(link.dense + j) = G.col(unit[j]);
}

}  // namespace wbc::controllers
