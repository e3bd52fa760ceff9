#pragma once
// A dense symmetric indefinite LDL^T factorisation with Bunch-Kaufman
// pivoting that skips the zeros of each pivot column, for the small KKT
// systems of Ipopt's interior point (ipopt_ma27_slot.h plugs it into Ipopt).
// Plain functions on caller-owned buffers, so that a factorisation can live
// in the work arrays Ipopt hands its linear solver.

namespace wbc::controllers::dense_ldlt {

// Bunch and Kaufman's alpha, (1 + sqrt(17)) / 8: the pivot threshold that
// minimises the bound on element growth.
constexpr double kBunchKaufmanAlpha = 0.6403882032022076;

// Fills order (n) with an elimination order for the symmetric sparsity
// pattern {(rows[e], cols[e])} (0-based, either triangle, duplicates
// allowed): greedy minimum degree, the node with the fewest remaining
// neighbours first (ties: the lowest index), its neighbours then joined into
// a clique; a node left with a single neighbour is followed by that
// neighbour if its elimination then adds no fill (its other neighbours are
// all joined). On an interior point's KKT system this eliminates each slack
// and then its constraint row, which Factorise can then take as a 2 x 2
// block without moving rows, and the dense x block last, so that each pivot
// column has as few nonzeros as the structure allows.
// Preconditions: n >= 1, every index in [0, n).
void MinimumDegreeOrder(int n, int nnz, const int* rows, const int* cols,
                        int* order);

// One factorisation  P^T A P = L D L^T  in caller-owned buffers:
//   s      (n x n, column-major): on entry the full symmetric matrix P^T A P
//          (both triangles), rows and columns in the order of perm; on exit
//          L (unit lower triangular, below the diagonal) and D (the diagonal,
//          and D(k+1, k) of each 2 x 2 block);
//   perm   (n): the original index at each position; on entry the
//          elimination order that s is in, on exit with the pivoting swaps;
//   pivot  (n): on exit 1 for a 1 x 1 block, 2 and then 0 for the two
//          positions of a 2 x 2 block, -1 for a zero pivot (D = 0, L = 0);
//   range  (2 n): on exit [first, last] of L's nonzero rows in each column
//          (first > last: none), first in range[0, n), last in range[n, 2n).
struct Factor {
  int n = 0;
  double* s = nullptr;
  int* perm = nullptr;
  int* pivot = nullptr;
  int* range = nullptr;
};

struct Inertia {
  int rank = 0;                  // n minus the zero pivots
  int negative_eigenvalues = 0;  // counted from D
};

// Factorises f.s in place (see Factor). Pivoting (Bunch and Kaufman,
// "Some stable methods for calculating inertia and solving symmetric linear
// systems", Math. Comp. 31, 1977): at position k, a 1 x 1 pivot unless the
// column's largest entry below the diagonal dominates the diagonal (by more
// than 1 / alpha), else the row r of that entry as a 1 x 1 or (k, r) as a
// 2 x 2 pivot; element growth stays bounded, and every 2 x 2 block has one
// positive and one negative eigenvalue. (A threshold below alpha keeps more
// structure, but MA27's threshold rule makes Ipopt stall on some of
// active_set_solver_test's random QPs at small thresholds, such as Ipopt's
// 1e-8, and miss the squat cross-check's bound at large ones, such as 0.1;
// see controllers/solvers/README.md.) A pivot
// column whose entries have all cancelled to 1e-12 of the largest of its
// original entries and of the terms its updates subtracted is a zero pivot
// (rank deficiency). Only the rows from the first to the last nonzero of
// each pivot column enter its update, so while the pivots come in order
// the cost follows the structure (a slack's column has one nonzero, a
// constraint row's the x block); a swap that brings a row with many
// nonzeros forward (an active constraint's row has a small pivot, which
// Bunch-Kaufman answers with an x row) makes the rest dense, up to n^3 / 3.
// Scratch: column_scale (n doubles).
Inertia Factorise(const Factor& f, double* column_scale);

// Solves A x = b with a factorisation from Factorise: rhs (n) holds b on
// entry, x on exit (zero-pivot components are set to 0). Scratch: work (n).
void Solve(const Factor& f, double* rhs, double* work);

}  // namespace wbc::controllers::dense_ldlt
