#include "mps/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <ranges>
#include <stdexcept>
#include <utility>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include <omp.h>

namespace mpsv::mps {
namespace {

// Particles sorted by cell (a counting sort, stable in particle index) with their positions copied in that order,
// so that the candidates of a particle, the five cells of each of five grid rows, are five contiguous runs of the
// copied arrays: the distance tests stream through memory and vectorise. Cells of half the cutoff: the 5 x 5 block
// (6.25 cutoff^2) holds 30 % fewer candidates than a 3 x 3 block of cutoff-sized cells (9 cutoff^2). The candidates
// come cell by cell, row by row, in particle order within a cell, the same order whatever the thread count.
struct CellGrid {
  double x0 = 0, y0 = 0, h = 1;
  int nx = 1, ny = 1;
  std::vector<int> cell_start;       // particles of cell c: order[cell_start[c] .. cell_start[c+1])
  std::vector<int> order, position;  // order[position[i]] = i
  std::vector<double> x, y;          // positions of order[k]

  int cellX(double px) const { return std::clamp(static_cast<int>((px - x0) / h), 0, nx - 1); }
  int cellY(double py) const { return std::clamp(static_cast<int>((py - y0) / h), 0, ny - 1); }

  static constexpr int kReach = 2;  // cells per cutoff

  void build(const Particles& p, double cutoff) {
    const std::size_t n = p.size();
    h = cutoff / kReach;
    const auto [xmin, xmax] = std::minmax_element(p.x.begin(), p.x.end());
    const auto [ymin, ymax] = std::minmax_element(p.y.begin(), p.y.end());
    x0 = *xmin;
    y0 = *ymin;
    nx = std::max(1, static_cast<int>((*xmax - x0) / h) + 1);
    ny = std::max(1, static_cast<int>((*ymax - y0) / h) + 1);
    cell_start.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
    std::vector<int> cell_of(n);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of[i] = cellY(p.y[i]) * nx + cellX(p.x[i]);
      ++cell_start[cell_of[i] + 1];
    }
    for (std::size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
    order.resize(n);
    position.resize(n);
    x.resize(n);
    y.resize(n);
    std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const int k = fill[cell_of[i]]++;
      order[k] = static_cast<int>(i);
      position[i] = k;
      x[k] = p.x[i];
      y[k] = p.y[i];
    }
  }

  // The runs [begin, end) of sorted candidates around (px, py): one per grid row of the block.
  template <class Run>
  void forEachRun(double px, double py, Run&& run) const {
    const int cx = cellX(px), cy = cellY(py);
    const int x_lo = std::max(0, cx - kReach), x_hi = std::min(nx - 1, cx + kReach);
    for (int yy = std::max(0, cy - kReach); yy <= std::min(ny - 1, cy + kReach); ++yy)
      run(cell_start[yy * nx + x_lo], cell_start[yy * nx + x_hi + 1]);
  }
};

// The kept candidates of one run [begin, end) of the sorted points, those closer than sqrt(c2) to (xi, yi) other
// than the point `self`, appended in run order to `near` (closer than sqrt(near2)) or `far` (the rest), whose counts
// advance. Each may write up to kRunSlack slots past its new end.
constexpr int kRunSlack = 8;
struct RunTest {
  const double* x;
  const double* y;
  double xi, yi, c2, near2;
  int self;
};

// Every candidate is written to both lists' next slots and kept in one by advancing its count: no branch on the
// distance, which mispredicts in a disordered flow where many candidates lie near the cutoff.
void keepScalar(const RunTest& t, int begin, int end, int* near, int& near_count, int* far, int& far_count) {
  for (int k = begin; k < end; ++k) {
    const double dx = t.x[k] - t.xi, dy = t.y[k] - t.yi;
    const double r2 = dx * dx + dy * dy;
    const bool kept = (r2 < t.c2) & (k != t.self);
    const bool close = r2 < t.near2;
    near[near_count] = k;
    far[far_count] = k;
    near_count += kept & close;
    far_count += kept & !close;
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
#define MPSV_HAVE_AVX512_SEARCH 1
// The same test, eight candidates at a time: the distances and comparisons of keepScalar in the same operations
// (no fused multiply-add: -ffp-contract=off), so the kept set is bit for bit the scalar one; the kept positions
// packed by a compress into a register and stored whole (a compress straight to memory is slow on some processors).
__attribute__((target("avx512f,avx512vl"))) void keepAvx512(const RunTest& t, int begin, int end, int* near,
                                                            int& near_count, int* far, int& far_count) {
  const __m512d xi = _mm512_set1_pd(t.xi), yi = _mm512_set1_pd(t.yi);
  const __m512d c2 = _mm512_set1_pd(t.c2), near2 = _mm512_set1_pd(t.near2);
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), self = _mm256_set1_epi32(t.self);
  for (int k = begin; k < end; k += 8) {
    const __mmask8 valid = static_cast<__mmask8>(end - k >= 8 ? 0xFF : (1u << (end - k)) - 1u);
    const __m512d dx = _mm512_sub_pd(_mm512_maskz_loadu_pd(valid, t.x + k), xi);
    const __m512d dy = _mm512_sub_pd(_mm512_maskz_loadu_pd(valid, t.y + k), yi);
    const __m512d r2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
    const __m256i index = _mm256_add_epi32(_mm256_set1_epi32(k), lanes);
    const __mmask8 kept = _mm512_mask_cmp_pd_mask(valid, r2, c2, _CMP_LT_OQ) &
                          static_cast<__mmask8>(~_mm256_cmpeq_epi32_mask(index, self));
    const __mmask8 close = _mm512_cmp_pd_mask(r2, near2, _CMP_LT_OQ);
    const __mmask8 kept_near = kept & close, kept_far = kept & static_cast<__mmask8>(~close);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(near + near_count), _mm256_maskz_compress_epi32(kept_near, index));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(far + far_count), _mm256_maskz_compress_epi32(kept_far, index));
    near_count += __builtin_popcount(kept_near);
    far_count += __builtin_popcount(kept_far);
  }
}
#endif

using KeepRun = void (*)(const RunTest&, int, int, int*, int&, int*, int&);

KeepRun candidateTest(NeighbourSearch search) {
#ifdef MPSV_HAVE_AVX512_SEARCH
  if (search != NeighbourSearch::Scalar && neighbourSearchHasAvx512()) return keepAvx512;
#endif
  if (search == NeighbourSearch::Avx512)
    throw std::runtime_error("the neighbour search's AVX-512 candidate test needs a processor with AVX-512");
  return keepScalar;
}

// The pair's geometry from the current positions: x_j - x_i and its length.
void setGeometry(Neighbour& nb, const Particles& p, long i) {
  nb.dx = p.x[nb.j] - p.x[i];
  nb.dy = p.y[nb.j] - p.y[i];
  nb.r = std::sqrt(nb.dx * nb.dx + nb.dy * nb.dy);
}

}  // namespace

void NeighbourList::partitionRows(const Particles& p) {
  const std::size_t n = rows();
  if (n > p.size()) {  // a list of more particles than these: no estimate, rows split evenly
    work_before.clear();
    return;
  }
  // In halves of a fluid row's work, so that the sums are exact integers.
  work_before.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    work_before[i + 1] = work_before[i] + (p.kind[i] == Kind::Dummy ? 0 : (p.kind[i] == Kind::Fluid ? 2 : 1));
}

RowRange NeighbourList::rowsOfThisThread(long begin, long end) const {
  const int t = omp_get_thread_num(), team = omp_get_num_threads();
  if (end <= begin) return {begin, begin};
  if (!rowsPartitioned() || end > static_cast<long>(rows()))
    return {begin + (end - begin) * t / team, begin + (end - begin) * (t + 1) / team};
  const long rows_end = static_cast<long>(rows()), chunks = (rows_end + kParticleChunk - 1) / kParticleChunk;
  auto workAtChunk = [&](long c) { return work_before[std::min(c * kParticleChunk, rows_end)]; };
  const double from = work_before[begin], to = work_before[end];
  auto boundary = [&](int k) {
    if (k == 0) return begin;
    if (k == team) return end;
    // The chunk bound nearest the target: it moves up with k, so the shares stay in order.
    const double target = from + (to - from) * k / team;
    // The first chunk bound with at least the target's work before it, or the one before if that is nearer.
    long c = *std::ranges::partition_point(std::views::iota(0L, chunks + 1),
                                           [&](long bound) { return workAtChunk(bound) < target; });
    if (c > 0 && target - workAtChunk(c - 1) < workAtChunk(c) - target) --c;
    return std::clamp(c * kParticleChunk, begin, end);
  };
  return {boundary(t), boundary(t + 1)};
}

namespace {

// Every pair of both parts of every row, from the current positions.
void refreshRows(const Particles& p, NeighbourList& list) {
  const auto n = static_cast<long>(list.rows());
#pragma omp parallel
  {
    const RowRange rows = list.rowsOfThisThread(0, n);
    for (auto [start, pairs] : {std::pair{&list.near_start, &list.near}, std::pair{&list.far_start, &list.far}})
      for (const long i : rows)
        for (int k = (*start)[i]; k < (*start)[i + 1]; ++k) setGeometry((*pairs)[k], p, i);
  }
}

// The pair (i, m) in row i, in either part; null if absent (a dummy i has no row).
Neighbour* findPair(NeighbourList& list, int i, int m) {
  for (int q = list.near_start[i]; q < list.near_start[i + 1]; ++q)
    if (list.near[q].j == m) return &list.near[q];
  for (int q = list.far_start[i]; q < list.far_start[i + 1]; ++q)
    if (list.far[q].j == m) return &list.far[q];
  return nullptr;
}

}  // namespace

bool neighbourSearchHasAvx512() {
#ifdef MPSV_HAVE_AVX512_SEARCH
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return has;
#else
  return false;
#endif
}

void buildNeighbours(const Particles& p, double cutoff, NeighbourList& out, double near_radius, double skin,
                     NeighbourSearch search) {
  const std::size_t n = p.size();
  out.cutoff = cutoff;
  out.near_radius = std::max(near_radius, 0.0);
  const double near_cutoff = out.near_radius > 0.0 ? std::min(out.near_radius + skin, cutoff) : 0.0;
  out.near_start.assign(n + 1, 0);
  out.far_start.assign(n + 1, 0);
  if (n == 0) {
    out.near.clear();
    out.far.clear();
    return;
  }
  CellGrid grid;
  grid.build(p, cutoff);
  const double c2 = cutoff * cutoff, near2 = near_cutoff * near_cutoff;
  const auto ni = static_cast<long>(n);
  const long chunks = (ni + kParticleChunk - 1) / kParticleChunk;
  // The sorted positions of the pairs each chunk of rows keeps, row after row, one list per part: the distances
  // are tested once, and the pairs written once the rows' offsets are known.
  std::vector<std::vector<int>>& near_found = out.found_near;
  std::vector<std::vector<int>>& far_found = out.found_far;
  near_found.resize(static_cast<std::size_t>(chunks));
  far_found.resize(static_cast<std::size_t>(chunks));

  // Pass 1: test the candidates and count each row's pairs; pass 2: write them. Both parallel, no atomics.
  const KeepRun keep = candidateTest(search);
  out.partitionRows(p);
  // The chunks of the calling thread's rows: their bounds are chunk bounds or the last row's end, which closes the
  // last chunk (a thread whose share is empty at the end takes no chunk).
  auto chunksOfThisThread = [&] {
    const auto [first, last] = out.rowsOfThisThread(0, ni);
    auto chunkAt = [&](long row) { return row == ni ? chunks : row / kParticleChunk; };
    return std::pair{chunkAt(first), chunkAt(last)};
  };
#pragma omp parallel
  {
    std::vector<int> near_row, far_row;      // the kept candidates of one row
    std::vector<int> near_chunk, far_chunk;  // those of the chunk's rows
    const auto [first, last] = chunksOfThisThread();
    for (long c = first; c < last; ++c) {
      // Filled in this thread's own vectors and swapped in whole: the chunks' vectors sit side by side, and where
      // two threads' runs of chunks meet, growing them in place would write one cache line from both at every row.
      near_chunk.swap(near_found[c]);
      far_chunk.swap(far_found[c]);
      near_chunk.clear();
      far_chunk.clear();
      for (long il = c * kParticleChunk; il < std::min(ni, (c + 1) * kParticleChunk); ++il) {
        const auto i = static_cast<std::size_t>(il);
        if (p.kind[i] == Kind::Dummy) continue;  // no row of its own
        const RunTest test{grid.x.data(), grid.y.data(), p.x[i], p.y[i], c2, near2, grid.position[i]};
        int candidates = 0;
        grid.forEachRun(test.xi, test.yi, [&](int begin, int end) { candidates += end - begin; });
        if (static_cast<int>(near_row.size()) < candidates + kRunSlack) {
          near_row.resize(candidates + kRunSlack);
          far_row.resize(candidates + kRunSlack);
        }
        int near_count = 0, far_count = 0;
        grid.forEachRun(test.xi, test.yi, [&](int begin, int end) {
          keep(test, begin, end, near_row.data(), near_count, far_row.data(), far_count);
        });
        near_chunk.insert(near_chunk.end(), near_row.begin(), near_row.begin() + near_count);
        far_chunk.insert(far_chunk.end(), far_row.begin(), far_row.begin() + far_count);
        out.near_start[i + 1] = near_count;
        out.far_start[i + 1] = far_count;
      }
      near_chunk.swap(near_found[c]);
      far_chunk.swap(far_found[c]);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    out.near_start[i + 1] += out.near_start[i];
    out.far_start[i + 1] += out.far_start[i];
  }
  out.near.resize(static_cast<std::size_t>(out.near_start[n]));
  out.far.resize(static_cast<std::size_t>(out.far_start[n]));
  // Pass 2: each chunk's rows are contiguous in both parts, and its found pairs fill them in order.
  auto fill = [&](long rows_begin, long rows_end, const std::vector<int>& found, const std::vector<int>& start,
                  std::vector<Neighbour>& pairs) {
    const int* k = found.data();
    for (long i = rows_begin; i < rows_end; ++i) {
      const double xi = p.x[i], yi = p.y[i];
      for (int q = start[i]; q < start[i + 1]; ++q, ++k) {
        const double dx = grid.x[*k] - xi, dy = grid.y[*k] - yi;
        pairs[q] = Neighbour{grid.order[*k], dx, dy, std::sqrt(dx * dx + dy * dy)};
      }
    }
  };
#pragma omp parallel
  {
    const auto [first, last] = chunksOfThisThread();
    for (long c = first; c < last; ++c) {
      const long rows_begin = c * kParticleChunk, rows_end = std::min(ni, rows_begin + kParticleChunk);
      fill(rows_begin, rows_end, near_found[c], out.near_start, out.near);
      fill(rows_begin, rows_end, far_found[c], out.far_start, out.far);
    }
  }
}

void refreshGeometry(const Particles& p, NeighbourList& list) {
  if (!list.rowsPartitioned()) list.partitionRows(p);
  refreshRows(p, list);
}

void refreshGeometryOf(const Particles& p, NeighbourList& list, const std::vector<int>& moved) {
  // Each moved particle costs a scan of its neighbours' rows: beyond a small share of the particles the full
  // refresh is cheaper.
  if (moved.size() * 16 > p.size()) {
    refreshGeometry(p, list);
    return;
  }
  for (const int m : moved) {
    if (static_cast<std::size_t>(m) >= list.rows()) continue;
    for (auto* part : {&list.near, &list.far}) {
      const std::vector<int>& start = part == &list.near ? list.near_start : list.far_start;
      for (int k = start[m]; k < start[m + 1]; ++k) {
        Neighbour& nb = (*part)[k];
        setGeometry(nb, p, m);
        // The same pair in the row of nb.j (none when it is a dummy, which has no row).
        if (Neighbour* back = findPair(list, nb.j, m)) setGeometry(*back, p, nb.j);
      }
    }
  }
}

void buildNeighboursBruteForce(const Particles& p, double cutoff, NeighbourList& out) {
  const std::size_t n = p.size();
  out.cutoff = cutoff;
  out.near_radius = 0.0;
  out.near_start.assign(n + 1, 0);
  out.far_start.assign(n + 1, 0);
  out.near.clear();
  out.far.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (p.kind[i] != Kind::Dummy)
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
        if (dx * dx + dy * dy < cutoff * cutoff)
          out.far.push_back({static_cast<int>(j), dx, dy, std::sqrt(dx * dx + dy * dy)});
      }
    out.far_start[i + 1] = static_cast<int>(out.far.size());
  }
  out.partitionRows(p);
}

}  // namespace mpsv::mps
