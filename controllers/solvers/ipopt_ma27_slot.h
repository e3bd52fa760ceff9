#pragma once
// dense_ldlt (dense_ldlt.h) behind the calling convention of HSL's MA27, so
// that Ipopt can use it as its linear solver: Debian's Ipopt 3.11 is built
// with HSL's run-time loader, whose public LSL_setMA27 (HSLLoader.h) takes
// the four MA27 entry points as function pointers. Ipopt's
// Ma27TSolverInterface then calls these functions where it would call MA27;
// "linear_solver ma27" selects them. No HSL code is involved: only the
// argument lists and the INFO fields Ipopt reads follow MA27's.
//
// Why: on the stack's ~100 x 100 KKT systems MUMPS 5.5's cost is nearly all
// fixed per-call overhead: an instance and an analysis per Ipopt solve, then
// each factorisation and back-solve (controllers/solvers/README.md). Here a
// solve needs no instance and no analysis worth the name, and the
// factorisation follows the KKT system's structure.
//
// Storage (all of it in the arrays Ipopt owns, so the functions keep no
// state and any number of Ipopt instances can use them):
//   IKEEP (3 N): [0, N) the minimum-degree elimination order (AD);
//   A (LA >= NZ + N^2 + 2 N): [0, NZ) the values Ipopt writes, untouched;
//     then the N x N factor of D A D, N doubles of scratch, and the
//     symmetric equilibration D (BD);
//   IW (LIW >= 4 N + 1): the factor's offset in A, its permutation, its
//     pivot blocks, its columns' nonzero rows (BD);
//   IW1 (2 N, BD): scratch. NSTEPS = MAXFRT = N, so CD's W has N doubles.
// Entries of either triangle are accepted and duplicates are summed, as by
// MA27.

namespace wbc::controllers::ma27_slot {

// The largest N accepted (MA27AD reports IFLAG = -1 beyond); IpoptSolver
// hands larger systems to MUMPS, which is faster there: on random QPs with
// 30 variables and two-sided rows the dense solver is faster below about
// 500 rows, MUMPS above. Active constraints give a row a
// small pivot that Bunch-Kaufman answers by pulling an x row forward, after
// which the rest is dense (n^3 / 3).
constexpr int kMaxDimension = 500;

// MA27ID: zero controls (ICNTL 30, CNTL 5). None is read: the pivoting is
// Bunch-Kaufman's whatever pivot tolerance (ma27_pivtol) Ipopt sets in
// CNTL(1).
void Ma27id(int* icntl, double* cntl);
// MA27AD: the elimination order from the pattern. INFO(1) (IFLAG): 0, or
// -1 (N < 1 or N > kMaxDimension), -2 (NZ < 0), 1 (an index out of
// range; INFO(2) how many). INFO(5), INFO(6): the LA and LIW that BD needs.
void Ma27ad(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw,
            int* ikeep, int* iw1, int* nsteps, int* iflag, int* icntl,
            double* cntl, int* info, double* ops);
// MA27BD: the factorisation. INFO(1): 0; 3 if rank deficient (INFO(2) the
// rank); -3 / -4 if LIW / LA is too small (INFO(2) the size needed).
// INFO(15): the number of negative eigenvalues. MAXFRT = N.
void Ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la,
            int* iw, int* liw, int* ikeep, int* nsteps, int* maxfrt, int* iw1,
            int* icntl, double* cntl, int* info);
// MA27CD: solves with the factorisation in A and IW; RHS is overwritten by
// the solution. W needs N doubles.
void Ma27cd(int* n, double* a, int* la, int* iw, int* liw, double* w,
            int* maxfrt, double* rhs, int* iw1, int* nsteps, int* icntl,
            double* cntl);

// Hands the four functions to Ipopt (LSL_setMA27), once per process;
// thread-safe. Call before an Ipopt solve with "linear_solver ma27".
void RegisterWithIpopt();

}  // namespace wbc::controllers::ma27_slot
