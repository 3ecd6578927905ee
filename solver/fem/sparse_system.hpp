// The linearized system of one Newton iteration (Alg. 1, lines 12-13):
// an Eigen sparse matrix whose sparsity pattern is built once from the
// element connectivity and reused for every step and iteration, solved by
// SuiteSparse UMFPACK (the system is unsymmetric in general: the
// co-rotational material tangent, the geometric stiffness and the pressure
// rows of the generalized trapezoidal rule). The symbolic analysis is done
// once, on the pattern alone; every iteration only refactorizes.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "model/problem.hpp"

namespace mmale::fem {

class SparseSystem {
 public:
  /// `element_unknowns[e]` lists the global unknown indices of element e
  /// (-1 for a constrained dof, skipped); every pair of an element's
  /// unknowns is a structural nonzero; UMFPACK orders the columns as
  /// `ordering` says.
  SparseSystem(int n_unknowns, const std::vector<std::vector<int>>& element_unknowns, FillOrdering ordering);
  ~SparseSystem();
  SparseSystem(const SparseSystem&) = delete;
  SparseSystem& operator=(const SparseSystem&) = delete;

  int n_unknowns() const { return n_unknowns_; }

  /// Zeroes the values, keeping the pattern.
  void clear();
  /// Adds the dense element matrix `local` (row-major, n x n with n the
  /// length of element_unknowns[e]) into the pattern.
  void add_element(int element, std::span<const double> local);
  /// Adds `value` to the diagonal entry of an unknown (every unknown belongs
  /// to an element, so its diagonal is in the pattern).
  void add_diagonal(int unknown, double value);

  /// Factorizes (the pattern is analysed on the first call) and solves
  /// A x = rhs. Returns false and a message if the matrix is singular.
  bool solve(std::span<const double> rhs, std::span<double> x, std::string& message);
  /// The matrix as a dense row-major array (for the tests of small systems).
  std::vector<double> dense() const;

 private:
  struct Matrix;
  int n_unknowns_ = 0;
  double ordering_ = 0.0;  // UMFPACK_ORDERING control value
  std::unique_ptr<Matrix> matrix_;
  std::vector<std::vector<std::int64_t>> positions_;  // per element, n x n, -1 if skipped
  std::vector<std::int64_t> diagonal_;                // per unknown
};

}  // namespace mmale::fem
