#include "mps/amg.hpp"

#include <fmt/format.h>

#include <omp.h>
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "mps/team.hpp"

namespace mpsv::mps {
namespace {

// y = M x, one row per iteration (y sized by the caller).
void multiply(const CsrView& m, const Eigen::VectorXd& x, Eigen::VectorXd& y, team::Run run) {
  team::forEach(run, m.rows, [&](long r) { y[r] = m.rowTimes(r, x.data()); });
}

// residual = b - A x (residual sized by the caller).
void residualOf(const CsrView& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x, Eigen::VectorXd& residual,
                team::Run run) {
  team::forEach(run, a.rows, [&](long r) { residual[r] = b[r] - a.rowTimes(r, x.data()); });
}

// The transpose, in parallel: each thread takes a contiguous block of rows, counts its entries per column, and
// writes them after those of the blocks before it, so every transposed row comes out sorted and the result is the
// same whatever the thread count.
CsrMatrix transposeOf(const CsrView& m) {
  CsrMatrix t;
  t.rows = m.cols;
  t.cols = m.rows;
  t.outer.assign(t.rows + 1, 0);
  t.inner.resize(m.nonZeros());
  t.value.resize(m.nonZeros());
  std::vector<std::vector<int>> next;  // per thread: where its next entry of each column goes
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), me = omp_get_thread_num();
#pragma omp single
    next.assign(threads, std::vector<int>(t.rows, 0));
    const long r0 = m.rows * me / threads, r1 = m.rows * (me + 1) / threads;
    std::vector<int>& mine = next[me];
    for (long r = r0; r < r1; ++r)
      for (int p = m.outer[r]; p < m.outer[r + 1]; ++p) ++mine[m.inner[p]];
#pragma omp barrier
#pragma omp single
    {
      for (long c = 0; c < t.rows; ++c) {
        int start = t.outer[c];
        for (int k = 0; k < threads; ++k) {
          const int count = next[k][c];
          next[k][c] = start;
          start += count;
        }
        t.outer[c + 1] = start;
      }
    }
    for (long r = r0; r < r1; ++r)
      for (int p = m.outer[r]; p < m.outer[r + 1]; ++p) {
        const int q = mine[m.inner[p]]++;
        t.inner[q] = static_cast<int>(r);
        t.value[q] = m.value[p];
      }
  }
  return t;
}

// C = A B (Gustavson: one accumulator row per thread), rows in parallel; each row is summed in the same order
// whatever the thread count. Columns come in the order of first appearance, not sorted: nothing in the cycle needs
// them sorted (the coarsest level is sorted by its conversion to column storage).
CsrMatrix productOf(const CsrView& a, const CsrView& b) {
  CsrMatrix c;
  c.rows = a.rows;
  c.cols = b.cols;
  c.outer.assign(c.rows + 1, 0);
  const long rows = a.rows;
#pragma omp parallel
  {
    std::vector<int> marker(b.cols, -1);
#pragma omp for schedule(static)
    for (long r = 0; r < rows; ++r) {
      int count = 0;
      for (int p = a.outer[r]; p < a.outer[r + 1]; ++p)
        for (int q = b.outer[a.inner[p]]; q < b.outer[a.inner[p] + 1]; ++q)
          if (marker[b.inner[q]] != r) {
            marker[b.inner[q]] = static_cast<int>(r);
            ++count;
          }
      c.outer[r + 1] = count;
    }
  }
  for (long r = 0; r < rows; ++r) c.outer[r + 1] += c.outer[r];
  c.inner.resize(c.outer[rows]);
  c.value.resize(c.outer[rows]);
#pragma omp parallel
  {
    std::vector<int> slot(b.cols, -1);
    std::vector<std::pair<int, double>> row;
#pragma omp for schedule(static)
    for (long r = 0; r < rows; ++r) {
      row.clear();
      for (int p = a.outer[r]; p < a.outer[r + 1]; ++p) {
        const double av = a.value[p];
        for (int q = b.outer[a.inner[p]]; q < b.outer[a.inner[p] + 1]; ++q) {
          const int col = b.inner[q];
          if (slot[col] < 0) {
            slot[col] = static_cast<int>(row.size());
            row.emplace_back(col, av * b.value[q]);
          } else {
            row[slot[col]].second += av * b.value[q];
          }
        }
      }
      for (const auto& e : row) slot[e.first] = -1;
      int out = c.outer[r];
      for (const auto& [col, v] : row) {
        c.inner[out] = col;
        c.value[out++] = v;
      }
    }
  }
  return c;
}

Eigen::VectorXd diagonalOf(const CsrView& a) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(a.rows);
  const long rows = a.rows;
  if (a.weak_first != nullptr) {  // a row with weak couplings ends in its diagonal (CsrView::weak_first)
#pragma omp parallel for schedule(static)
    for (long r = 0; r < rows; ++r) d[r] = a.value[a.outer[r + 1] - 1];
    return d;
  }
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r)
    for (int p = a.outer[r]; p < a.outer[r + 1]; ++p)
      if (a.inner[p] == r) d[r] = a.value[p];
  return d;
}

// max_i sum_j |a_ij| / a_ii: the Gershgorin bound of the spectral radius of D^-1 A (an upper bound, so a Jacobi
// weight taken from it never makes the smoother diverge).
double gershgorinBound(const CsrView& a, const Eigen::VectorXd& diag) {
  double bound = 0.0;
  const long rows = a.rows;
#pragma omp parallel for schedule(static) reduction(max : bound)
  for (long r = 0; r < rows; ++r) {
    double s = 0.0;
    for (int p = a.outer[r]; p < a.outer[r + 1]; ++p) s += std::abs(a.value[p]);
    bound = std::max(bound, s / diag[r]);
  }
  return bound;
}

// Greedy aggregation over the strong couplings (Vanek, Mandel & Brezina): pass 1 makes an aggregate of every
// unknown whose strong neighbours are all free, with them; pass 2 attaches what is left to the aggregate of its
// strongest pass-1 neighbour; pass 3 groups the rest with their free strong neighbours. Unknowns without a
// strong coupling (rows dominated by their diagonal, next to the free surface) stay out (-1): the smoother
// alone damps their error. Returns the number of aggregates.
int aggregate(const CsrView& a, const std::vector<char>& strong, std::vector<int>& aggregate_of) {
  const long n = a.rows;
  const int* outer = a.outer;
  const int* inner = a.inner;
  const double* value = a.value;
  aggregate_of.assign(n, -1);
  std::vector<char> has_strong(n, 0);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i)
    for (int p = outer[i]; p < outer[i + 1]; ++p) has_strong[i] |= strong[p];
  int count = 0;
  for (long i = 0; i < n; ++i) {
    if (aggregate_of[i] >= 0 || !has_strong[i]) continue;
    bool free = true;
    for (int p = outer[i]; p < outer[i + 1] && free; ++p)
      if (strong[p] && aggregate_of[inner[p]] >= 0) free = false;
    if (!free) continue;
    aggregate_of[i] = count;
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      if (strong[p]) aggregate_of[inner[p]] = count;
    ++count;
  }
  const std::vector<int> first_pass = aggregate_of;
  for (long i = 0; i < n; ++i) {
    if (aggregate_of[i] >= 0 || !has_strong[i]) continue;
    double best = 0.0;
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      if (strong[p] && first_pass[inner[p]] >= 0 && std::abs(value[p]) > best) {
        best = std::abs(value[p]);
        aggregate_of[i] = first_pass[inner[p]];
      }
  }
  for (long i = 0; i < n; ++i) {
    if (aggregate_of[i] >= 0 || !has_strong[i]) continue;
    aggregate_of[i] = count;
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      if (strong[p] && aggregate_of[inner[p]] < 0) aggregate_of[inner[p]] = count;
    ++count;
  }
  return count;
}

// P = (I - omega D_F^-1 A_F) P0 with P0 the aggregation map and A_F the filtered matrix: strong couplings kept,
// weak ones added to the diagonal, so that A_F has A's row sums and P keeps the constant where P0 has it.
CsrMatrix smoothedProlongation(const CsrView& a, const std::vector<char>& strong, const std::vector<int>& aggregate_of,
                               int aggregates, double weight) {
  const long n = a.rows;
  const int* outer = a.outer;
  const int* inner = a.inner;
  const double* value = a.value;
  Eigen::VectorXd filtered_diag(n);
  double bound = 0.0;
#pragma omp parallel for schedule(static) reduction(max : bound)
  for (long i = 0; i < n; ++i) {
    double own = 0.0, lumped = 0.0, off = 0.0;
    for (int p = outer[i]; p < outer[i + 1]; ++p) {
      if (inner[p] == i)
        own = value[p];
      else if (strong[p])
        off += std::abs(value[p]);
      else
        lumped += value[p];
    }
    // Lumping could only break a row that is not diagonally dominant (a coarse level); keep its diagonal then.
    const double d = own + lumped > 0.0 ? own + lumped : own;
    filtered_diag[i] = d;
    bound = std::max(bound, (d + off) / d);
  }
  const double omega = weight / bound;
  // Row i of P has at most one entry per aggregate among i and its strong neighbours: fill rows at that bound in
  // parallel, then compact.
  std::vector<int> bound_start(n + 1, 0);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    int count = 1;
    for (int p = outer[i]; p < outer[i + 1]; ++p) count += strong[p];
    bound_start[i + 1] = count;
  }
  for (long i = 0; i < n; ++i) bound_start[i + 1] += bound_start[i];
  std::vector<int> cols(bound_start[n]), used(n, 0);
  std::vector<double> vals(bound_start[n]);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    int* c = cols.data() + bound_start[i];
    double* v = vals.data() + bound_start[i];
    int k = 0;
    auto add = [&](int col, double x) {
      for (int e = 0; e < k; ++e)
        if (c[e] == col) {
          v[e] += x;
          return;
        }
      c[k] = col;
      v[k++] = x;
    };
    if (aggregate_of[i] >= 0) add(aggregate_of[i], 1.0);
    const double s = omega / filtered_diag[i];
    for (int p = outer[i]; p < outer[i + 1]; ++p) {
      const int j = inner[p];
      if (aggregate_of[j] < 0) continue;
      if (j == i)
        add(aggregate_of[j], -s * filtered_diag[i]);
      else if (strong[p])
        add(aggregate_of[j], -s * value[p]);
    }
    for (int e1 = 1; e1 < k; ++e1)  // sort the few columns
      for (int e2 = e1; e2 > 0 && c[e2 - 1] > c[e2]; --e2) {
        std::swap(c[e2 - 1], c[e2]);
        std::swap(v[e2 - 1], v[e2]);
      }
    used[i] = k;
  }
  CsrMatrix prolongation;
  prolongation.rows = n;
  prolongation.cols = aggregates;
  prolongation.outer.assign(n + 1, 0);
  for (long i = 0; i < n; ++i) prolongation.outer[i + 1] = prolongation.outer[i] + used[i];
  prolongation.inner.resize(prolongation.outer[n]);
  prolongation.value.resize(prolongation.outer[n]);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    std::copy_n(cols.begin() + bound_start[i], used[i], prolongation.inner.begin() + prolongation.outer[i]);
    std::copy_n(vals.begin() + bound_start[i], used[i], prolongation.value.begin() + prolongation.outer[i]);
  }
  return prolongation;
}

}  // namespace

void SmoothedAggregationAmg::setup(const CsrView& a_in) {
  ++builds_;
  solves_since_build_ = 0;
  iterations_after_build_ = -1;
  rebuild_next_ = options_.reuse_solves <= 1;
  levels_.clear();
  level_unknowns_.clear();
  level_nonzeros_.clear();
  ok_ = true;
  fine_ = a_in;
  CsrView a = a_in;  // this level's matrix: the input on the finest level, then `owned`
  CsrMatrix owned;
  double theta = options_.strength;
  while (a.rows > options_.coarsest_unknowns && static_cast<int>(levels_.size()) + 1 < options_.max_levels) {
    const Eigen::VectorXd diag = diagonalOf(a);
    if (!(diag.minCoeff() > 0.0)) {
      ok_ = false;
      return;
    }
    std::vector<char> strong(a.nonZeros(), 0);
    const long rows = a.rows;
#pragma omp parallel for schedule(static)
    for (long r = 0; r < rows; ++r)
      for (int p = a.outer[r]; p < a.outer[r + 1]; ++p) {
        const int c = a.inner[p];
        strong[p] = c != r && std::abs(a.value[p]) >= theta * std::sqrt(diag[r] * diag[c]);
      }
    std::vector<int> aggregate_of;
    const int aggregates = aggregate(a, strong, aggregate_of);
    if (aggregates == 0 || aggregates > 0.8 * static_cast<double>(a.rows)) break;  // coarsening stalled

    Level level;
    level.prolongation = smoothedProlongation(a, strong, aggregate_of, aggregates, options_.smoother_weight);
    level.restriction = transposeOf(level.prolongation);
    const double omega = options_.smoother_weight / gershgorinBound(a, diag);
    level.omega_over_diag = omega * diag.cwiseInverse();
    CsrMatrix coarse = productOf(level.restriction, productOf(a, level.prolongation));
    level_unknowns_.push_back(a.rows);
    level_nonzeros_.push_back(a.nonZeros());
    level.a = std::move(owned);  // the storage moves with its buffer: `a` is not used again
    levels_.push_back(std::move(level));
    owned = std::move(coarse);
    a = owned.view();
    theta *= 0.5;
  }
  if (!levels_.empty()) setFineSmoother(fine_);
  sizeWorkspace();
  level_unknowns_.push_back(a.rows);
  level_nonzeros_.push_back(a.nonZeros());
  // The coarsest level, solved exactly: its lower triangle is all a sparse LDL^T reads.
  coarsest_ = toEigen(a);
  if (coarsest_.rows() > 0) {
    coarse_solver_.compute(coarsest_);
    ok_ = coarse_solver_.info() == Eigen::Success;
  }
}

void SmoothedAggregationAmg::prepare(const CsrView& a, const std::vector<int>& previous_row) {
  if (startsAfresh() || previous_row.empty() || !ok_ || static_cast<long>(previous_row.size()) != a.rows) {
    setup(a);
    return;
  }
  refreshFinestLevel(a, previous_row);
}

void SmoothedAggregationAmg::solved(int iterations) {
  ++solves_since_build_;
  if (iterations_after_build_ < 0) iterations_after_build_ = iterations;
  rebuild_next_ = solves_since_build_ >= options_.reuse_solves ||
                  iterations > options_.rebuild_growth * std::max(iterations_after_build_, 1);
}

// The coarse levels stay those of the matrix they were built for: the coarse correction P C P^T with the
// earlier levels' cycle C (SPD on its own levels) is SPD for any P, and the Jacobi sweeps around it, weighted from
// the new matrix's Gershgorin bound, converge on it, so the cycle stays a valid CG preconditioner. A new unknown
// gets an empty prolongator row: the smoother alone corrects it.
void SmoothedAggregationAmg::refreshFinestLevel(const CsrView& a, const std::vector<int>& previous_row) {
  Level& top = levels_.front();
  const Eigen::VectorXd diag = diagonalOf(a);
  if (!(diag.minCoeff() > 0.0)) {
    setup(a);  // reports the breakdown
    return;
  }
  ++reuses_;
  fine_ = a;
  setFineSmoother(a);
  const CsrMatrix& old = top.prolongation;
  CsrMatrix carried;
  carried.rows = a.rows;
  carried.cols = old.cols;
  carried.outer.assign(a.rows + 1, 0);
  for (long r = 0; r < a.rows; ++r) {
    const int from = previous_row[r];
    const bool kept = from >= 0 && from < old.rows;
    carried.outer[r + 1] = carried.outer[r] + (kept ? old.outer[from + 1] - old.outer[from] : 0);
  }
  carried.inner.resize(carried.outer[a.rows]);
  carried.value.resize(carried.outer[a.rows]);
  const long rows = a.rows;
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) {
    const int count = carried.outer[r + 1] - carried.outer[r];
    if (count == 0) continue;
    const int from = previous_row[r];
    std::copy_n(old.inner.begin() + old.outer[from], count, carried.inner.begin() + carried.outer[r]);
    std::copy_n(old.value.begin() + old.outer[from], count, carried.value.begin() + carried.outer[r]);
  }
  top.prolongation = std::move(carried);
  top.restriction = transposeOf(top.prolongation);
  level_unknowns_.front() = a.rows;
  level_nonzeros_.front() = a.nonZeros();
  sizeWorkspace();
}

void SmoothedAggregationAmg::setFineSmoother(const CsrView& a) {
  Level& top = levels_.front();
  fine_lumped_.clear();
  if (options_.smoother_radius <= 0.0 || a.weak_first == nullptr) {
    const Eigen::VectorXd diag = diagonalOf(a);
    top.omega_over_diag = (options_.smoother_weight / gershgorinBound(a, diag)) * diag.cwiseInverse();
    return;
  }
  // Row r: the entries before weak_first[r], then its diagonal plus the weak couplings (the last entry is the
  // diagonal). The lumped diagonal of a diagonally dominant row stays positive; the Gershgorin bound is the lumped
  // matrix's.
  const long rows = a.rows;
  fine_lumped_.resize(rows);
  top.omega_over_diag.resize(rows);
  double bound = 0.0;
  bool positive = true;
#pragma omp parallel for schedule(static) reduction(max : bound) reduction(&& : positive)
  for (long r = 0; r < rows; ++r) {
    const int last = a.outer[r + 1] - 1;
    double lumped = a.value[last], off = 0.0;
    for (int p = a.weak_first[r]; p < last; ++p) lumped += a.value[p];
    for (int p = a.outer[r]; p < a.weak_first[r]; ++p) off += std::abs(a.value[p]);
    fine_lumped_[r] = lumped;
    positive = positive && lumped > 0.0;
    bound = std::max(bound, (off + std::abs(lumped)) / lumped);
  }
  if (!positive) {  // not dominant enough to lump: the full rows
    CsrView full = a;
    full.weak_first = nullptr;
    setFineSmoother(full);
    return;
  }
  const double omega = options_.smoother_weight / bound;
  for (long r = 0; r < rows; ++r) top.omega_over_diag[r] = omega / fine_lumped_[r];
  fine_near_.rows = rows;
  fine_near_.cols = a.cols;
  fine_near_.outer.resize(rows + 1);
  fine_near_.outer[0] = 0;
  for (long r = 0; r < rows; ++r) fine_near_.outer[r + 1] = fine_near_.outer[r] + (a.weak_first[r] - a.outer[r]);
  fine_near_.inner.resize(fine_near_.outer[rows]);
  fine_near_.value.resize(fine_near_.outer[rows]);
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) {
    const int count = a.weak_first[r] - a.outer[r];
    std::copy_n(a.inner + a.outer[r], count, fine_near_.inner.begin() + fine_near_.outer[r]);
    std::copy_n(a.value + a.outer[r], count, fine_near_.value.begin() + fine_near_.outer[r]);
  }
}

void SmoothedAggregationAmg::sizeWorkspace() {
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    Level& level = levels_[l];
    const auto n = level.prolongation.rows, coarse = level.prolongation.cols;
    for (Eigen::VectorXd* v : {&level.residual, &level.swept, &level.coarse_residual, &level.coarse_step}) v->resize(n);
    for (Eigen::VectorXd* v : {&level.coarse_rhs, &level.coarse_x}) v->resize(coarse);
  }
}

void SmoothedAggregationAmg::cycle(std::size_t l, const Eigen::VectorXd& b, Eigen::VectorXd& x, team::Run run) const {
  if (l == levels_.size()) {
    team::once(run, [&] { x = coarsest_.rows() > 0 ? Eigen::VectorXd(coarse_solver_.solve(b)) : Eigen::VectorXd(); });
    return;
  }
  const CsrView a = matrixAt(l);
  if (run == team::Run::Shared && !team::worthSharing(a.nonZeros())) {
    team::once([&] { cycle(l, b, x, team::Run::Alone); });
    return;
  }
  const Level& level = levels_[l];
  const auto n = static_cast<long>(b.size());
  const double* w = level.omega_over_diag.data();
  const int* outer = a.outer;
  const int* inner = a.inner;
  const double* value = a.value;
  if (x.size() != n) team::once(run, [&] { x.resize(n); });  // the same branch in every thread
  // The smoother's matrix: A, or on a lumping finest level the couplings before each row's weak ones (their copy,
  // fine_near_) plus the lumped diagonal (setFineSmoother); `lumping` is a compile-time flag, so that the full rows'
  // loops stay as they were.
  const double* lumped_diag = fine_lumped_.data();
  auto smooth = [&](auto lumping) {
    constexpr bool kLumped = decltype(lumping)::value;
    const int* row_outer = kLumped ? fine_near_.outer.data() : outer;
    const int* row_inner = kLumped ? fine_near_.inner.data() : inner;
    const double* row_value = kLumped ? fine_near_.value.data() : value;
    auto smootherRow = [&](long i, auto&& term) {
      const double s = rowSum(row_outer[i], row_outer[i + 1], [&](int p) { return row_value[p] * term(row_inner[p]); });
      if constexpr (kLumped) return s + lumped_diag[i] * term(static_cast<int>(i));
      return s;
    };
    // The first sweep from x = 0 (x = w b) and the residual b - A x after it, with the operations and their order
    // of the plain sweeps; w b goes to x first, so that a row gathers one vector, not two.
    team::forEach(run, n, [&](long i) { x[i] = w[i] * b[i]; });
    team::forEach(run, n, [&](long i) { level.residual[i] = b[i] - smootherRow(i, [&](int j) { return x[j]; }); });
    // Jacobi sweep x <- x + w (b - A x), out of place.
    auto sweep = [&] {
      team::forEach(
          run, n, [&](long i) { level.swept[i] = x[i] + w[i] * (b[i] - smootherRow(i, [&](int j) { return x[j]; })); });
      team::once(run, [&] { x.swap(level.swept); });
    };
    for (int s = 1; s < options_.smoothing_sweeps; ++s) {
      sweep();
      team::forEach(run, n, [&](long i) { level.residual[i] = b[i] - smootherRow(i, [&](int j) { return x[j]; }); });
    }
    multiply(level.restriction, level.residual, level.coarse_rhs, run);
    coarseCorrection(l + 1, level.coarse_rhs, level.coarse_x, run);
    const CsrView prolongation = level.prolongation.view();
    team::forEach(run, n, [&](long i) { x[i] += prolongation.rowTimes(i, level.coarse_x.data()); });  // x += P e
    for (int s = 0; s < options_.smoothing_sweeps; ++s) sweep();
  };
  if (l == 0 && lumpsFineLevel())
    smooth(std::true_type{});
  else
    smooth(std::false_type{});
}

void SmoothedAggregationAmg::coarseCorrection(std::size_t l, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                              team::Run run) const {
  if (l == levels_.size()) {
    cycle(l, b, x, run);  // exact
    return;
  }
  const CsrView a = matrixAt(l);
  if (run == team::Run::Shared && !team::worthSharing(a.nonZeros())) {  // every cycle of a small level on one thread
    team::once([&] { coarseCorrection(l, b, x, team::Run::Alone); });
    return;
  }
  cycle(l, b, x, run);
  // Further cycles on the remaining residual: x += B (b - A x). Each is the same symmetric cycle, so the
  // correction (I - (I - B A)^k) A^-1 stays symmetric and positive definite.
  const Level& level = levels_[l];
  for (int k = 1; k < options_.cycle_index; ++k) {
    residualOf(a, b, x, level.coarse_residual, run);
    cycle(l, level.coarse_residual, level.coarse_step, run);
    team::forEach(run, static_cast<long>(x.size()), [&](long i) { x[i] += level.coarse_step[i]; });
  }
}

void SmoothedAggregationAmg::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  cycle(0, r, z, team::Run::Shared);
}

double SmoothedAggregationAmg::operatorComplexity() const {
  if (level_nonzeros_.empty() || level_nonzeros_.front() == 0) return 1.0;
  double total = 0.0;
  for (long nnz : level_nonzeros_) total += static_cast<double>(nnz);
  return total / static_cast<double>(level_nonzeros_.front());
}

std::string SmoothedAggregationAmg::describe() const {
  return fmt::format(
      "smoothed-aggregation AMG {} (strength {}, {} damped-Jacobi sweep{} each side, exact below {} unknowns{})",
      options_.cycle_index == 1   ? "V-cycle"
      : options_.cycle_index == 2 ? "W-cycle"
                                  : fmt::format("{}-cycle", options_.cycle_index),
      options_.strength, options_.smoothing_sweeps, options_.smoothing_sweeps == 1 ? "" : "s",
      options_.coarsest_unknowns,
      options_.reuse_solves <= 1
          ? ""
          : fmt::format("; a hierarchy serves up to {} solves, rebuilt once the CG iterations exceed {} times those "
                        "after its build",
                        options_.reuse_solves, options_.rebuild_growth));
}

}  // namespace mpsv::mps
