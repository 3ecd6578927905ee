#include "fem/sparse_system.hpp"

#include <Eigen/Sparse>
#include <Eigen/UmfPackSupport>
#include <algorithm>

namespace mmale::fem {

struct SparseSystem::Matrix {
  Eigen::SparseMatrix<double> a;
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
  bool analysed = false;
};

SparseSystem::SparseSystem(int n_unknowns, const std::vector<std::vector<int>>& element_unknowns,
                           FillOrdering ordering)
    : n_unknowns_(n_unknowns),
      ordering_(ordering == FillOrdering::amd     ? UMFPACK_ORDERING_AMD
                : ordering == FillOrdering::metis ? UMFPACK_ORDERING_METIS
                                                  : UMFPACK_ORDERING_CHOLMOD),
      matrix_(std::make_unique<Matrix>()) {
  std::vector<Eigen::Triplet<double>> pattern;
  for (const auto& dofs : element_unknowns)
    for (int i : dofs)
      for (int j : dofs)
        if (i >= 0 && j >= 0) pattern.emplace_back(i, j, 0.0);
  Eigen::SparseMatrix<double>& a = matrix_->a;
  a.resize(n_unknowns, n_unknowns);
  a.setFromTriplets(pattern.begin(), pattern.end());
  a.makeCompressed();
  // Position of every element entry in the compressed column storage.
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  positions_.resize(element_unknowns.size());
  diagonal_.assign(static_cast<std::size_t>(n_unknowns), -1);
  for (std::size_t e = 0; e < element_unknowns.size(); ++e) {
    const auto& dofs = element_unknowns[e];
    const std::size_t n = dofs.size();
    positions_[e].assign(n * n, -1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        if (dofs[i] < 0 || dofs[j] < 0) continue;
        const int* begin = inner + outer[dofs[j]];
        const int* end = inner + outer[dofs[j] + 1];
        positions_[e][i * n + j] = std::lower_bound(begin, end, dofs[i]) - inner;
        if (i == j) diagonal_[static_cast<std::size_t>(dofs[i])] = positions_[e][i * n + j];
      }
  }
}

SparseSystem::~SparseSystem() = default;

void SparseSystem::clear() { std::fill_n(matrix_->a.valuePtr(), matrix_->a.nonZeros(), 0.0); }

void SparseSystem::add_element(int element, std::span<const double> local) {
  double* values = matrix_->a.valuePtr();
  const auto& pos = positions_[static_cast<std::size_t>(element)];
  for (std::size_t k = 0; k < pos.size(); ++k)
    if (pos[k] >= 0) values[pos[k]] += local[k];
}

void SparseSystem::add_diagonal(int unknown, double value) {
  matrix_->a.valuePtr()[diagonal_[static_cast<std::size_t>(unknown)]] += value;
}

std::vector<double> SparseSystem::dense() const {
  const Eigen::MatrixXd a(matrix_->a);
  std::vector<double> values(static_cast<std::size_t>(n_unknowns_) * n_unknowns_);
  for (int i = 0; i < n_unknowns_; ++i)
    for (int j = 0; j < n_unknowns_; ++j) values[static_cast<std::size_t>(i) * n_unknowns_ + j] = a(i, j);
  return values;
}

bool SparseSystem::solve(std::span<const double> rhs, std::span<double> x, std::string& message) {
  if (n_unknowns_ == 0) return true;
  Matrix& m = *matrix_;
  if (!m.analysed) {
    // UMFPACK's symbolic analysis reads the values for its statistics of the
    // diagonal (and so its strategy): analysed with every entry 1, it depends
    // on the pattern alone, not on which step solves first, so that a run
    // restarted from a checkpoint factorizes exactly as the uninterrupted one.
    m.lu.umfpackControl()(UMFPACK_ORDERING) = ordering_;
    Eigen::SparseMatrix<double> pattern = m.a;
    std::fill(pattern.valuePtr(), pattern.valuePtr() + pattern.nonZeros(), 1.0);
    m.lu.analyzePattern(pattern);
    if (m.lu.info() != Eigen::Success) {
      message = "UMFPACK: symbolic analysis of the system failed";
      return false;
    }
    m.analysed = true;
  }
  m.lu.factorize(m.a);
  if (m.lu.info() != Eigen::Success) {
    message = "UMFPACK: the linearized system is singular (a mechanism or an unsupported region?)";
    return false;
  }
  const Eigen::Map<const Eigen::VectorXd> b(rhs.data(), n_unknowns_);
  Eigen::Map<Eigen::VectorXd> result(x.data(), n_unknowns_);
  result = m.lu.solve(b);
  if (m.lu.info() != Eigen::Success || !result.allFinite()) {
    message = "UMFPACK: the solve failed or gave non-finite values";
    return false;
  }
  return true;
}

}  // namespace mmale::fem
