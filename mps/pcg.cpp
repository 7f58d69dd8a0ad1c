#include "mps/pcg.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mps/team.hpp"

namespace mpsv::mps {
namespace {

// Reduction chunk: fixed, so sums do not depend on the thread count; small, so that a few thousand unknowns still
// split evenly between the threads (chunks of 2048 would put 4 096 of 4 500 rows on one of two threads).
constexpr Eigen::Index kChunk = 256;

long chunksOf(Eigen::Index n) { return static_cast<long>((n + kChunk - 1) / kChunk); }

// One thread's handle on the team's sums: the shared parts and the thread's own turn between their buffers.
struct Sums {
  team::SumParts& parts;
  int turn = 0;
};

// Sum of per_row(i) over [0, n) in fixed chunks (team::sum).
template <class PerRange>
double sumOverChunks(Eigen::Index n, Sums& sums, PerRange&& per_range) {
  return team::sum(chunksOf(n), sums.parts, sums.turn,
                   [&](long c) { return per_range(c * kChunk, std::min<Eigen::Index>(n, (c + 1) * kChunk)); });
}

double dot(const Eigen::VectorXd& u, const Eigen::VectorXd& v, Sums& sums) {
  return sumOverChunks(u.size(), sums, [&](Eigen::Index begin, Eigen::Index end) {
    double s = 0.0;
    for (Eigen::Index i = begin; i < end; ++i) s += u[i] * v[i];
    return s;
  });
}

// q = A p and the dot product p.q in one loop.
double multiplyDot(const CsrView& a, const Eigen::VectorXd& p, Eigen::VectorXd& q, Sums& sums) {
  return sumOverChunks(p.size(), sums, [&](Eigen::Index begin, Eigen::Index end) {
    double d = 0.0;
    for (Eigen::Index r = begin; r < end; ++r) {
      const double s = a.rowTimes(r, p.data());
      q[r] = s;
      d += p[r] * s;
    }
    return d;
  });
}

// x += alpha p, r -= alpha q and the new r.r in one loop.
double updateAndNorm(double alpha, const Eigen::VectorXd& p, const Eigen::VectorXd& q, Eigen::VectorXd& x,
                     Eigen::VectorXd& r, Sums& sums) {
  return sumOverChunks(p.size(), sums, [&](Eigen::Index begin, Eigen::Index end) {
    double d = 0.0;
    for (Eigen::Index i = begin; i < end; ++i) {
      x[i] += alpha * p[i];
      r[i] -= alpha * q[i];
      d += r[i] * r[i];
    }
    return d;
  });
}

}  // namespace

CgResult preconditionedConjugateGradient(const CsrView& a, const Preconditioner& m, const Eigen::VectorXd& b,
                                         Eigen::VectorXd& x, double tolerance, int max_iterations) {
  CgResult result;
  const Eigen::Index n = b.size();
  team::SumParts parts(chunksOf(n));
  Eigen::VectorXd r(n), z(n), p(n), q(n);
  team::Barrier barrier;
  // One team for the whole solve (mps/team.hpp). The scalars are private: every thread computes the same ones from
  // the same sums, so all take the same branches.
#pragma omp parallel
  {
    const team::Member member(barrier);
    Sums sums{parts};
    const double b_norm2 = dot(b, b, sums);
    const double threshold2 = tolerance * tolerance * b_norm2;
    double r_norm2 = 0.0;
    int it = 0;
    if (b_norm2 == 0.0) {
      team::forEach(n, [&](long i) { x[i] = 0.0; });
    } else {
      team::forEach(n, [&](long i) { r[i] = b[i] - a.rowTimes(i, x.data()); });  // r = b - A x
      r_norm2 = dot(r, r, sums);
      if (r_norm2 > threshold2) {
        m.apply(r, z);
        team::forEach(n, [&](long i) { p[i] = z[i]; });
        double rz = dot(r, z, sums);
        while (it < max_iterations) {
          const double alpha = rz / multiplyDot(a, p, q, sums);
          ++it;
          r_norm2 = updateAndNorm(alpha, p, q, x, r, sums);
          if (!std::isfinite(r_norm2) || r_norm2 <= threshold2) break;
          m.apply(r, z);
          const double rz_new = dot(r, z, sums);
          const double beta = rz_new / rz;
          rz = rz_new;
          team::forEach(n, [&](long i) { p[i] = z[i] + beta * p[i]; });
        }
      }
    }
    team::once([&] {
      result.iterations = it;
      result.residual = b_norm2 == 0.0 ? 0.0 : std::sqrt(r_norm2 / b_norm2);
      result.converged = b_norm2 == 0.0 || (std::isfinite(r_norm2) && r_norm2 <= threshold2);
    });
  }
  return result;
}

}  // namespace mpsv::mps
