#include "mps/ppe.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "mps/operators.hpp"
#include "mps/pcg.hpp"

namespace mpsv::mps {
namespace {

// c_ij of mps/ppe.hpp: the Laplacian model's pair coefficient (the standard (2d/(lambda n0)) w without one), times
// the pair's harmonic density factor when the settings carry a per-particle density.
class PairCoefficient {
 public:
  PairCoefficient(const KernelSet& k, const PpeSettings& s)
      : a_(2.0 * kDim / (k.lambda * k.n0_lap)),
        model_(s.laplacian),
        re_(model_ ? model_->radius() : k.re_lap),
        rho0_(s.reference_density),
        density_(s.particle_density) {}
  double radius() const { return re_; }
  double operator()(int i, int j, double r) const {
    double c = model_ ? model_->coefficient(r) : a_ * weight(r, re_);
    if (density_) c *= densityFactor(i, j);
    return c;
  }
  // operator()(i, nb.j, nb.r) of every pair of `pairs` (of row i) into c[0 ..].
  void row(int i, const PairSpan& pairs, double* c) const {
    if (model_) {
      model_->rowCoefficients(pairs, c);
    } else {
      double* next = c;
      for (const Neighbour& nb : pairs) *next++ = a_ * weight(nb.r, re_);
    }
    if (density_)
      for (const Neighbour& nb : pairs) *c++ *= densityFactor(i, nb.j);
  }

 private:
  // The pair's harmonic density factor (multi_density only).
  double densityFactor(int i, int j) const { return 2.0 * rho0_ / ((*density_)[i] + (*density_)[j]); }

  double a_;
  const LaplacianModel* model_;
  double re_, rho0_;
  const std::vector<double>* density_;
};

}  // namespace

void PressurePoisson::assemble(const Particles& p, const NeighbourList& nl, const KernelSet& k, double dt,
                               const std::vector<double>& source, const PpeSettings& s) {
  const std::size_t n = p.size();
  unknown_of_.assign(n, -1);
  particle_of_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (p.kind[i] != Kind::Dummy && !p.surface[i]) {
      unknown_of_[i] = static_cast<int>(particle_of_.size());
      particle_of_.push_back(static_cast<int>(i));
    }
  const auto m = static_cast<long>(particle_of_.size());
  const double diag_extra = s.compressibility * s.reference_density / (dt * dt);
  const double memory = s.compressibility_on_change ? diag_extra : 0.0;  // weight of p^n in the source
  const PairCoefficient coefficient(k, s);
  const double re = coefficient.radius();
  const SurfaceCondition* surface = s.surface;
  const bool extrapolating = surface && surface->extrapolates();
  if (extrapolating) shared_row_.assign(m, 0);
  // Each row's couplings to pairs at least this far apart go after the others (CsrView::weak_first), for a
  // preconditioner that reads them apart; the distance is symmetric, so the split is too.
  const double weak_distance = preconditionerFor(s).weakCouplingRadius() * k.l0;

  // CSR, one row per unknown, in one pass over the neighbour list (the largest array of the step): each row is
  // filled at its bound (diagonal + every listed neighbour) in parallel, then the rows are packed. The buffers are
  // members, so their memory is reused from step to step.
  std::vector<int>& bound = row_bound_;
  bound.assign(m + 1, 0);
  for (long r = 0; r < m; ++r) bound[r + 1] = bound[r] + 1 + static_cast<int>(nl.count(particle_of_[r]));
  bounded_inner_.resize(bound[m]);
  bounded_values_.resize(bound[m]);
  std::vector<int>& outer = matrix_.outer;
  outer.assign(m + 1, 0);
  weak_local_.resize(m);
  rhs_.resize(m);
  solution_.resize(m);
  // The rows of each thread's particles (the list's partition), here and in the packing below.
  auto unknownsOfThisThread = [&] {
    const RowRange rows = nl.rowsOfThisThread(0, static_cast<long>(n));
    auto row_of = [&](long i) {
      return std::lower_bound(particle_of_.begin(), particle_of_.end(), i) - particle_of_.begin();
    };
    return RowRange{row_of(rows.first), row_of(rows.last)};
  };
#pragma omp parallel
  {
    std::vector<double> row_coefficients;
    for (const long r : unknownsOfThisThread()) {
      const int i = particle_of_[r];
      const PairSpan pairs = nl.within(i, re);
      row_coefficients.resize(pairs.size());
      coefficient.row(i, pairs, row_coefficients.data());
      int* inner = bounded_inner_.data();
      double* values = bounded_values_.data();
      // In the row's bound: the couplings forward from its start, the weak ones backward from the slot before its
      // last, which takes the diagonal; packed, the row is couplings, weak couplings, diagonal (mps/csr.hpp).
      const int row_begin = bound[r], diagonal = bound[r + 1] - 1;
      int strong = 0, weak = 0;
      double diag = 0.0;  // the couplings; the compressibility term is added last
      // With an extrapolating surface condition the Dirichlet couplings are summed apart, in full and shared, and
      // the condition decides per row which one the diagonal takes (mps/surface_condition.hpp); a row that keeps
      // p = 0 at the surface centres takes the sum of all its couplings in list order, the standard row's diagonal
      // bit for bit.
      double dirichlet = 0.0, dirichlet_shared = 0.0, coupling = 0.0;
      const double* next_coefficient = row_coefficients.data();
      for (const Neighbour& nb : pairs) {
        const double c = *next_coefficient++;
        if (nb.r >= re || p.kind[nb.j] == Kind::Dummy) continue;
        const int col = unknown_of_[nb.j];
        if (extrapolating) {
          coupling += c;
          if (col < 0) {
            dirichlet += c;
            dirichlet_shared += c * surface->share(p, nb.j, nb.dx / nb.r, nb.dy / nb.r, nb.r);
            continue;
          }
        }
        diag += c;
        if (col < 0) continue;  // a surface neighbour: p = 0 at its centre
        // Written to both ends, kept at one: in list order the weak pairs interleave with the others, and a branch
        // on them would mispredict. The two ends meet at most at this entry's slot.
        const bool is_weak = weak_distance > 0.0 && nb.r >= weak_distance;
        inner[row_begin + strong] = col;
        values[row_begin + strong] = -c;
        inner[diagonal - 1 - weak] = col;
        values[diagonal - 1 - weak] = -c;
        strong += !is_weak;
        weak += is_weak;
      }
      if (extrapolating) {
        const bool shared = surface->extrapolatesRow(dirichlet, coupling);
        diag = shared ? diag + dirichlet_shared : coupling;
        shared_row_[r] = shared;
      }
      inner[diagonal] = static_cast<int>(r);
      values[diagonal] = diag + diag_extra;
      weak_local_[r] = strong;
      outer[r + 1] = strong + weak + 1;
      rhs_[r] = source[i] + memory * p.p[i];
      solution_[r] = p.p[i];
    }
  }
  for (long r = 0; r < m; ++r) outer[r + 1] += outer[r];
  // Packed into the matrix's own storage, whose capacity is reused from step to step.
  matrix_.rows = matrix_.cols = m;
  matrix_.inner.resize(outer[m]);
  matrix_.value.resize(outer[m]);
  matrix_.weak_first.resize(m);
#pragma omp parallel
  for (const long r : unknownsOfThisThread()) {
    const int strong = weak_local_[r], tail = outer[r + 1] - outer[r] - strong;  // weak couplings and the diagonal
    matrix_.weak_first[r] = outer[r] + strong;
    std::copy_n(bounded_inner_.begin() + bound[r], strong, matrix_.inner.begin() + outer[r]);
    std::copy_n(bounded_values_.begin() + bound[r], strong, matrix_.value.begin() + outer[r]);
    std::copy_n(bounded_inner_.begin() + bound[r + 1] - tail, tail, matrix_.inner.begin() + outer[r] + strong);
    std::copy_n(bounded_values_.begin() + bound[r + 1] - tail, tail, matrix_.value.begin() + outer[r] + strong);
  }
}

// Each surface particle j gets the value the rows of its unknown neighbours i assumed at j: their ghost-fluid
// extrapolation (1 - share_ij) p_i (0 from a row that kept p = 0 at j), averaged with the pair coefficients.
void PressurePoisson::fillSurface(Particles& p, const NeighbourList& nl, const KernelSet& k,
                                  const PpeSettings& s) const {
  const SurfaceCondition& surface = *s.surface;
  const PairCoefficient coefficient(k, s);
  const double re = coefficient.radius();
  const auto n = static_cast<long>(p.size());
#pragma omp parallel
  for (const long j : nl.rowsOfThisThread(static_cast<long>(p.firstFluid()), n)) {
    if (!p.surface[j]) continue;
    double sum = 0.0, weights = 0.0;
    for (const Neighbour& nb : nl.within(j, re)) {
      const int row = unknown_of_[nb.j];
      if (nb.r >= re || row < 0) continue;
      const double c = coefficient(nb.j, static_cast<int>(j), nb.r);
      // The pair seen from the unknown nb.j towards j.
      const double share =
          shared_row_[row] ? surface.share(p, static_cast<int>(j), -nb.dx / nb.r, -nb.dy / nb.r, nb.r) : 1.0;
      sum += c * (1.0 - share) * p.p[nb.j];
      weights += c;
    }
    p.p[j] = weights > 0.0 ? sum / weights : 0.0;
  }
}

// previous_row_[r]: the row that unknown r's particle had in the last solve (-1: none), found by particle id so that
// removed particles do not shift it; empty when no row continues one of the last solve.
void PressurePoisson::mapRowsToLastSolve(const Particles& p) {
  const auto m = particle_of_.size();
  previous_row_.assign(m, -1);
  for (std::size_t r = 0; r < m; ++r) {
    const std::int64_t id = p.id[particle_of_[r]];
    if (id >= 0 && static_cast<std::size_t>(id) < row_of_id_.size()) previous_row_[r] = row_of_id_[id];
  }
  if (std::all_of(previous_row_.begin(), previous_row_.end(), [](int r) { return r < 0; })) previous_row_.clear();
  std::int64_t max_id = -1;
  for (const int i : particle_of_) max_id = std::max(max_id, p.id[i]);
  row_of_id_.assign(static_cast<std::size_t>(max_id + 1), -1);
  for (std::size_t r = 0; r < m; ++r)
    if (p.id[particle_of_[r]] >= 0) row_of_id_[p.id[particle_of_[r]]] = static_cast<int>(r);
}

PpeResult PressurePoisson::solve(Particles& p, const NeighbourList& nl, const KernelSet& k, double dt,
                                 const std::vector<double>& source, const PpeSettings& s) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  PpeResult result;
  const auto t0 = Clock::now();
  if (s.surface) s.surface->prepare(p, nl, k);
  assemble(p, nl, k, dt, source, s);
  const auto t1 = Clock::now();
  result.assemble_seconds = seconds(t0, t1);
  result.unknowns = static_cast<int>(particle_of_.size());
  if (result.unknowns > 0) {
    Preconditioner& preconditioner = preconditionerFor(s);
    mapRowsToLastSolve(p);
    const long builds_before = preconditioner.builds();
    preconditioner.prepare(matrix_, previous_row_);
    result.preconditioner_built = preconditioner.builds() > builds_before;
    const auto t2 = Clock::now();
    const CgResult cg =
        preconditionedConjugateGradient(matrix_, preconditioner, rhs_, solution_, s.tolerance, s.max_iterations);
    result.preconditioner_seconds = seconds(t1, t2);
    result.cg_seconds = seconds(t2, Clock::now());
    preconditioner.solved(cg.iterations);
    result.iterations = cg.iterations;
    result.residual = cg.residual;
    result.converged = cg.converged && preconditioner.ok();
  }
  for (std::size_t i = 0; i < p.size(); ++i) p.p[i] = unknown_of_[i] >= 0 ? solution_[unknown_of_[i]] : 0.0;
  if (s.surface && s.surface->extrapolates()) fillSurface(p, nl, k, s);
  return result;
}

}  // namespace mpsv::mps
