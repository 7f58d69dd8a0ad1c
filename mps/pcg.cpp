#include "mps/pcg.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mpsv::mps {
namespace {

constexpr Eigen::Index kChunk = 2048;  // reduction chunk: fixed, so sums do not depend on the thread count

double dot(const Eigen::VectorXd& u, const Eigen::VectorXd& v, std::vector<double>& partial) {
  const Eigen::Index n = u.size(), chunks = (n + kChunk - 1) / kChunk;
  partial.assign(chunks, 0.0);
#pragma omp parallel for schedule(static)
  for (Eigen::Index c = 0; c < chunks; ++c) {
    const Eigen::Index end = std::min(n, (c + 1) * kChunk);
    double s = 0.0;
    for (Eigen::Index i = c * kChunk; i < end; ++i) s += u[i] * v[i];
    partial[c] = s;
  }
  double s = 0.0;
  for (double p : partial) s += p;
  return s;
}

// y = A x, row by row (the symmetric column storage read as rows).
void multiply(const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* value = a.valuePtr();
  const auto n = static_cast<long>(a.rows());
#pragma omp parallel for schedule(static)
  for (long r = 0; r < n; ++r) {
    double s = 0.0;
    for (int p = outer[r]; p < outer[r + 1]; ++p) s += value[p] * x[inner[p]];
    y[r] = s;
  }
}

}  // namespace

CgResult preconditionedConjugateGradient(const Eigen::SparseMatrix<double>& a, const Preconditioner& m,
                                         const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                                         int max_iterations) {
  CgResult result;
  const Eigen::Index n = b.size();
  std::vector<double> partial;
  const double b_norm2 = dot(b, b, partial);
  if (b_norm2 == 0.0) {
    x.setZero();
    result.converged = true;
    return result;
  }
  const double threshold2 = tolerance * tolerance * b_norm2;
  Eigen::VectorXd r(n), z(n), p(n), q(n);
  multiply(a, x, q);
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < n; ++i) r[i] = b[i] - q[i];
  double r_norm2 = dot(r, r, partial);
  if (r_norm2 <= threshold2) {
    result.residual = std::sqrt(r_norm2 / b_norm2);
    result.converged = true;
    return result;
  }
  m.apply(r, z);
  p = z;
  double rz = dot(r, z, partial);
  int it = 0;
  while (it < max_iterations) {
    multiply(a, p, q);
    const double alpha = rz / dot(p, q, partial);
#pragma omp parallel for schedule(static)
    for (Eigen::Index i = 0; i < n; ++i) {
      x[i] += alpha * p[i];
      r[i] -= alpha * q[i];
    }
    ++it;
    r_norm2 = dot(r, r, partial);
    if (!std::isfinite(r_norm2) || r_norm2 <= threshold2) break;
    m.apply(r, z);
    const double rz_new = dot(r, z, partial);
    const double beta = rz_new / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static)
    for (Eigen::Index i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
  }
  result.iterations = it;
  result.residual = std::sqrt(r_norm2 / b_norm2);
  result.converged = std::isfinite(r_norm2) && r_norm2 <= threshold2;
  return result;
}

}  // namespace mpsv::mps
