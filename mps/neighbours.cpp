#include "mps/neighbours.hpp"

#include <algorithm>
#include <cmath>

namespace mpsv::mps {
namespace {

struct CellGrid {
  double x0 = 0, y0 = 0, h = 1;
  int nx = 1, ny = 1;
  std::vector<int> cell_start;  // particles of cell c: order[cell_start[c] .. cell_start[c+1])
  std::vector<int> order;

  int cellX(double x) const { return std::clamp(static_cast<int>((x - x0) / h), 0, nx - 1); }
  int cellY(double y) const { return std::clamp(static_cast<int>((y - y0) / h), 0, ny - 1); }

  void build(const Particles& p, double cutoff) {
    const std::size_t n = p.size();
    h = cutoff;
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
    std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[cell_of[i]]++] = static_cast<int>(i);
  }
};

template <class Visit>
void forEachCandidate(const CellGrid& g, const Particles& p, std::size_t i, Visit&& visit) {
  const int cx = g.cellX(p.x[i]), cy = g.cellY(p.y[i]);
  for (int yy = std::max(0, cy - 1); yy <= std::min(g.ny - 1, cy + 1); ++yy)
    for (int xx = std::max(0, cx - 1); xx <= std::min(g.nx - 1, cx + 1); ++xx) {
      const int c = yy * g.nx + xx;
      for (int k = g.cell_start[c]; k < g.cell_start[c + 1]; ++k) visit(g.order[k]);
    }
}

}  // namespace

void buildNeighbours(const Particles& p, double cutoff, NeighbourList& out) {
  const std::size_t n = p.size();
  out.cutoff = cutoff;
  out.start.assign(n + 1, 0);
  if (n == 0) {
    out.pairs.clear();
    return;
  }
  CellGrid grid;
  grid.build(p, cutoff);
  const double c2 = cutoff * cutoff;
  const auto ni = static_cast<long>(n);

  // Pass 1: count; pass 2: fill. Both parallel, no atomics.
#pragma omp parallel for schedule(dynamic, kParticleChunk)
  for (long il = 0; il < ni; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (p.kind[i] == Kind::Dummy) continue;
    int count = 0;
    forEachCandidate(grid, p, i, [&](int j) {
      if (static_cast<std::size_t>(j) == i) return;
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      if (dx * dx + dy * dy < c2) ++count;
    });
    out.start[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) out.start[i + 1] += out.start[i];
  out.pairs.resize(static_cast<std::size_t>(out.start[n]));
#pragma omp parallel for schedule(dynamic, kParticleChunk)
  for (long il = 0; il < ni; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (p.kind[i] == Kind::Dummy) continue;
    int k = out.start[i];
    forEachCandidate(grid, p, i, [&](int j) {
      if (static_cast<std::size_t>(j) == i) return;
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      const double r2 = dx * dx + dy * dy;
      if (r2 < c2) out.pairs[k++] = {j, dx, dy, std::sqrt(r2)};
    });
    (void)k;  // the traversal order is fixed by the grid, so sums do not depend on the thread count
  }
}

void refreshGeometry(const Particles& p, NeighbourList& list) {
  const auto n = static_cast<long>(p.size());
#pragma omp parallel for schedule(dynamic, kParticleChunk)
  for (long il = 0; il < n; ++il) {
    for (int k = list.start[il]; k < list.start[il + 1]; ++k) {
      Neighbour& nb = list.pairs[k];
      nb.dx = p.x[nb.j] - p.x[il];
      nb.dy = p.y[nb.j] - p.y[il];
      nb.r = std::sqrt(nb.dx * nb.dx + nb.dy * nb.dy);
    }
  }
}

void buildNeighboursBruteForce(const Particles& p, double cutoff, NeighbourList& out) {
  const std::size_t n = p.size();
  out.cutoff = cutoff;
  out.start.assign(n + 1, 0);
  out.pairs.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (p.kind[i] != Kind::Dummy)
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
        if (dx * dx + dy * dy < cutoff * cutoff)
          out.pairs.push_back({static_cast<int>(j), dx, dy, std::sqrt(dx * dx + dy * dy)});
      }
    out.start[i + 1] = static_cast<int>(out.pairs.size());
  }
}

}  // namespace mpsv::mps
