#include "controllers/solvers/ipopt_ma27_slot.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <vector>

#include <HSLLoader.h>

#include "controllers/solvers/dense_ldlt.h"

namespace wbc::controllers::ma27_slot {
namespace {

// MA27's INFO entries that Ipopt reads (1-based in MA27's documentation).
constexpr int kIflag = 0;     // INFO(1)
constexpr int kIerror = 1;    // INFO(2)
constexpr int kNrlnec = 4;    // INFO(5): LA needed
constexpr int kNirnec = 5;    // INFO(6): LIW needed
constexpr int kNegative = 14; // INFO(15): negative eigenvalues
constexpr int kInfoSize = 20;

// The sizes of A and IW that BD needs (see the storage in the header).
std::int64_t RealsNeeded(int n, int nz) {
  return std::int64_t{nz} + std::int64_t{n} * n + 2 * n;
}
int IntegersNeeded(int n) { return 4 * n + 1; }

// Triplet e's 0-based indices into *i, *j; false when either is outside
// [0, dim) (MA27AD reports those, the others skip them).
bool Entry(int dim, const int* irn, const int* icn, int e, int* i, int* j) {
  *i = irn[e] - 1;
  *j = icn[e] - 1;
  return *i >= 0 && *i < dim && *j >= 0 && *j < dim;
}

// Sweeps of the symmetric equilibration below: Ruiz's iteration halves the
// distance of every row's largest entry from 1 (in logarithm) per sweep.
constexpr int kEquilibrationSweeps = 3;

// Fills d (dim) with a symmetric scaling that brings the largest entry of
// every row of D A D near 1 (Ruiz, "A scaling algorithm to equilibrate both
// rows and columns norms in matrices", RAL-TR-2001-034), from the triplets
// (duplicates each count alone). An interior point's KKT entries span twenty
// orders of magnitude near the end of a solve; equilibrated, the pivot tests
// compare like with like (MUMPS, which Ipopt uses otherwise, scales too).
// Scratch: row_max (dim).
void Equilibrate(int dim, int nz, const int* irn, const int* icn, const double* a, double* d,
                 double* row_max) {
  std::fill(d, d + dim, 1.0);
  for (int sweep = 0; sweep < kEquilibrationSweeps; ++sweep) {
    std::fill(row_max, row_max + dim, 0.0);
    for (int e = 0; e < nz; ++e) {
      int i, j;
      if (!Entry(dim, irn, icn, e, &i, &j)) continue;
      const double v = std::abs(d[i] * a[e] * d[j]);
      row_max[i] = std::max(row_max[i], v);
      row_max[j] = std::max(row_max[j], v);
    }
    for (int i = 0; i < dim; ++i) {
      if (row_max[i] > 0.0) d[i] /= std::sqrt(row_max[i]);
    }
  }
}

// The factorisation's place in A and IW once BD has set IW(1), the offset;
// after the factor come n doubles of scratch and then the scaling.
dense_ldlt::Factor FactorIn(int n, double* a, int* iw) {
  return {n, a + iw[0], iw + 1, iw + 1 + n, iw + 1 + 2 * n};
}
double* ScratchIn(int n, double* a, int* iw) { return a + iw[0] + std::int64_t{n} * n; }
double* ScalingIn(int n, double* a, int* iw) { return ScratchIn(n, a, iw) + n; }

}  // namespace

void Ma27id(int* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
}

void Ma27ad(int* n, int* nz, const int* irn, const int* icn, int* /*iw*/,
            int* /*liw*/, int* ikeep, int* /*iw1*/, int* nsteps, int* /*iflag*/,
            int* /*icntl*/, double* /*cntl*/, int* info, double* ops) {
  std::fill(info, info + kInfoSize, 0);
  const int dim = *n;
  if (dim < 1 || dim > kMaxDimension) {
    info[kIflag] = -1;
    info[kIerror] = dim;
    return;
  }
  if (*nz < 0) {
    info[kIflag] = -2;
    info[kIerror] = *nz;
    return;
  }
  // The in-range pattern, 0-based (IW may be shorter than 2 NZ, so a copy).
  std::vector<int> rows, cols;
  rows.reserve(*nz);
  cols.reserve(*nz);
  int out_of_range = 0;
  for (int e = 0; e < *nz; ++e) {
    int i, j;
    if (!Entry(dim, irn, icn, e, &i, &j)) {
      ++out_of_range;
      continue;
    }
    rows.push_back(i);
    cols.push_back(j);
  }
  if (out_of_range > 0) {
    info[kIflag] = 1;
    info[kIerror] = out_of_range;
  }
  dense_ldlt::MinimumDegreeOrder(dim, static_cast<int>(rows.size()),
                                 rows.data(), cols.data(), ikeep);
  *nsteps = dim;
  info[kNrlnec] = static_cast<int>(RealsNeeded(dim, *nz));
  info[kNirnec] = IntegersNeeded(dim);
  *ops = static_cast<double>(dim) * dim * dim / 3.0;
}

void Ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la,
            int* iw, int* liw, int* ikeep, int* /*nsteps*/, int* maxfrt,
            int* iw1, int* /*icntl*/, double* /*cntl*/, int* info) {
  std::fill(info, info + kInfoSize, 0);
  const int dim = *n;
  if (*liw < IntegersNeeded(dim)) {
    info[kIflag] = -3;
    info[kIerror] = IntegersNeeded(dim);
    return;
  }
  if (*la < RealsNeeded(dim, *nz)) {
    info[kIflag] = -4;
    info[kIerror] = static_cast<int>(RealsNeeded(dim, *nz));
    return;
  }
  iw[0] = *nz;
  const dense_ldlt::Factor f = FactorIn(dim, a, iw);
  double* d = ScalingIn(dim, a, iw);
  Equilibrate(dim, *nz, irn, icn, a, d, ScratchIn(dim, a, iw));
  // D A D, rows and columns in the elimination order.
  int* position = iw1;  // position[i]: where original index i is eliminated
  for (int k = 0; k < dim; ++k) position[ikeep[k]] = k;
  std::fill(f.s, f.s + std::int64_t{dim} * dim, 0.0);
  for (int e = 0; e < *nz; ++e) {
    int i, j;
    if (!Entry(dim, irn, icn, e, &i, &j)) continue;
    const int p = position[i], q = position[j];
    const double v = d[i] * a[e] * d[j];
    f.s[p + std::int64_t{q} * dim] += v;
    if (p != q) f.s[q + std::int64_t{p} * dim] += v;
  }
  std::copy(ikeep, ikeep + dim, f.perm);
  const dense_ldlt::Inertia inertia = dense_ldlt::Factorise(f, ScratchIn(dim, a, iw));
  info[kNegative] = inertia.negative_eigenvalues;
  if (inertia.rank < dim) {
    info[kIflag] = 3;
    info[kIerror] = inertia.rank;
  }
  *maxfrt = dim;
}

void Ma27cd(int* n, double* a, int* /*la*/, int* iw, int* /*liw*/, double* w,
            int* /*maxfrt*/, double* rhs, int* /*iw1*/, int* /*nsteps*/,
            int* /*icntl*/, double* /*cntl*/) {
  // A x = b  <=>  (D A D) (D^-1 x) = D b.
  const int dim = *n;
  const double* d = ScalingIn(dim, a, iw);
  for (int i = 0; i < dim; ++i) rhs[i] *= d[i];
  dense_ldlt::Solve(FactorIn(dim, a, iw), rhs, w);
  for (int i = 0; i < dim; ++i) rhs[i] *= d[i];
}

void RegisterWithIpopt() {
  static std::once_flag once;
  std::call_once(once, [] {
    LSL_setMA27(&Ma27ad, &Ma27bd, &Ma27cd, &Ma27id);
  });
}

}  // namespace wbc::controllers::ma27_slot
