// Zero-fill incomplete Cholesky, A ~ L L^T with L on the sparsity pattern of A's lower triangle: the IC of the
// classic ICCG of MPS codes. Eigen's own IncompleteCholesky (threshold fill-in, AMD reordering, rescaling) cost
// more per step to build than the whole CG solve it saved on these matrices (run.json stage_seconds, dam break
// at L/40).
// Block variant for threads: the unknowns are cut into `blocks` contiguous ranges and the couplings between
// ranges are left out of the factor (block-Jacobi IC), so the factorisation and both triangular solves run one
// block per thread. The block count is a setting, not the thread count, so the preconditioner (and so every
// CG iterate) is the same whatever number of threads runs it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mps/preconditioner.hpp"

namespace mpsv::mps {

class ZeroFillIncompleteCholesky : public Preconditioner {
 public:
  explicit ZeroFillIncompleteCholesky(int blocks = 1) : blocks_(blocks < 1 ? 1 : blocks) {}

  void setup(const CsrView& a) override {
    ++builds_;
    factorise(a.rows, a.outer, a.inner, a.value);
  }
  long builds() const override { return builds_; }
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override;
  std::string describe() const override;

  // `outer`/`inner`/`values`: a symmetric matrix in compressed rows with both triangles stored, columns in any
  // order; its lower triangle is factorised.
  void factorise(Eigen::Index n, const int* outer, const int* inner, const double* values);
  // z = (L L^T)^-1 z
  void apply(Eigen::VectorXd& z) const;

  bool ok() const override { return ok_; }
  Eigen::Index rows() const { return n_; }
  int shifts() const { return shifts_; }
  int blocks() const { return blocks_; }

 private:
  Eigen::Index blockBegin(int b) const { return n_ * b / blocks_; }

  int blocks_;
  Eigen::Index n_ = 0;
  std::vector<int> row_start_, col_;  // strictly lower part of L, row-major, sorted columns
  std::vector<double> value_;
  std::vector<double> diag_;  // L_ii
  bool ok_ = true;
  int shifts_ = 0;
  long builds_ = 0;
};

}  // namespace mpsv::mps
