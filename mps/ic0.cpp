#include "mps/ic0.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "mps/team.hpp"

namespace mpsv::mps {

void ZeroFillIncompleteCholesky::factorise(Eigen::Index n, const int* outer, const int* inner, const double* values) {
  // The matrix is symmetric: the entries of row j with index < j (and in j's block) are row j of the lower
  // triangle.
  n_ = n;
  const int blocks = static_cast<int>(std::min<Eigen::Index>(blocks_, std::max<Eigen::Index>(n_, 1)));
  blocks_ = blocks;
  row_start_.assign(n_ + 1, 0);
  std::vector<double> a_diag(n_, 0.0);
  std::vector<int> row_count(n_, 0);
  std::vector<int> block_of(n_, 0);
  for (int b = 0; b < blocks_; ++b)
    for (Eigen::Index j = blockBegin(b); j < blockBegin(b + 1); ++j) block_of[j] = b;
  for (Eigen::Index j = 0; j < n_; ++j) {
    const Eigen::Index first = blockBegin(block_of[j]);
    for (int p = outer[j]; p < outer[j + 1]; ++p)
      if (inner[p] < j && inner[p] >= first) ++row_count[j];
  }
  for (Eigen::Index j = 0; j < n_; ++j) row_start_[j + 1] = row_start_[j] + row_count[j];
  col_.resize(row_start_[n_]);
  value_.resize(row_start_[n_]);
  diag_.assign(n_, 0.0);
  int shifts = 0;
  bool ok = true;
#pragma omp parallel for schedule(static, 1) reduction(+ : shifts) reduction(&& : ok)
  for (int b = 0; b < blocks_; ++b) {
    const Eigen::Index first = blockBegin(b), last = blockBegin(b + 1);
    for (Eigen::Index j = first; j < last; ++j) {
      int q = row_start_[j];
      for (int p = outer[j]; p < outer[j + 1]; ++p) {
        if (inner[p] < j && inner[p] >= first) {
          col_[q] = inner[p];
          value_[q++] = values[p];
        } else if (inner[p] == j) {
          a_diag[j] = values[p];
        }
      }
      // The rows may come with their columns in any order; the factorisation merges sorted rows.
      for (int a1 = row_start_[j] + 1; a1 < q; ++a1)
        for (int b1 = a1; b1 > row_start_[j] && col_[b1 - 1] > col_[b1]; --b1) {
          std::swap(col_[b1 - 1], col_[b1]);
          std::swap(value_[b1 - 1], value_[b1]);
        }
    }
    // Row i: L_ik = (A_ik - sum_{j<k} L_ij L_kj) / L_kk, L_ii = sqrt(A_ii - sum_k L_ik^2), the sums over the
    // common pattern of rows i and k (two sorted lists).
    for (Eigen::Index i = first; i < last; ++i) {
      const int bi = row_start_[i], ei = row_start_[i + 1];
      double sum_sq = 0.0;
      for (int p = bi; p < ei; ++p) {
        const int k = col_[p];
        double s = value_[p];
        int q = bi, r = row_start_[k];
        const int er = row_start_[k + 1];
        while (q < p && r < er) {
          if (col_[q] == col_[r])
            s -= value_[q++] * value_[r++];
          else if (col_[q] < col_[r])
            ++q;
          else
            ++r;
        }
        value_[p] = s / diag_[k];
        sum_sq += value_[p] * value_[p];
      }
      double d = a_diag[i] - sum_sq;
      if (!(d > 1e-12 * a_diag[i])) {
        // Breakdown (not expected for these M-matrices): keep the diagonal of A, which is still SPD.
        d = a_diag[i];
        ++shifts;
      }
      if (!(d > 0.0)) {
        ok = false;
        d = 1.0;
      }
      diag_[i] = std::sqrt(d);
    }
  }
  shifts_ = shifts;
  ok_ = ok;
}

void ZeroFillIncompleteCholesky::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  team::once([&] { z = r; });
  apply(z);
}

// The blocks shared by the team of the solve (mps/team.hpp), one thread per block at a time.
void ZeroFillIncompleteCholesky::apply(Eigen::VectorXd& z) const {
#pragma omp for schedule(static, 1) nowait
  for (int b = 0; b < blocks_; ++b) {
    const Eigen::Index first = blockBegin(b), last = blockBegin(b + 1);
    for (Eigen::Index i = first; i < last; ++i) {  // L y = r
      double s = z[i];
      for (int p = row_start_[i]; p < row_start_[i + 1]; ++p) s -= value_[p] * z[col_[p]];
      z[i] = s / diag_[i];
    }
    for (Eigen::Index i = last - 1; i >= first; --i) {  // L^T z = y, column-oriented on the rows of L
      z[i] /= diag_[i];
      const double zi = z[i];
      for (int p = row_start_[i]; p < row_start_[i + 1]; ++p) z[col_[p]] -= value_[p] * zi;
    }
  }
  team::wait();
}

std::string ZeroFillIncompleteCholesky::describe() const {
  return fmt::format("zero-fill incomplete Cholesky ({} diagonal block{})", blocks_, blocks_ == 1 ? "" : "s");
}

}  // namespace mpsv::mps
