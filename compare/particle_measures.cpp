// Front, column height and overflow for particle data (see definitions.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "compare/definitions.hpp"

namespace mpsv::compare {
namespace {

struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Label of the largest cluster of points linked closer than `link`; one entry per point. The candidates of a point
// are the points of the 3 x 3 cells around its own (half of them, below), the cells at least `link` wide and the
// points sorted by cell (a counting sort); a cloud spread far beyond its count, a splash, gets wider cells rather
// than a grid of mostly empty ones. The clusters do not depend on the order in which pairs are found (each set's
// root is its smallest point), so neither does the result.
std::vector<bool> largestCluster(const std::vector<Vec2>& pts, double link) {
  const int n = static_cast<int>(pts.size());
  std::vector<bool> in(n, false);
  if (n == 0) return in;
  const auto finite = [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Vec2& p : pts)
    if (finite(p)) {
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
    }
  const double max_cells = 16.0 * n + 1024.0;
  double cell = link;
  if (std::isfinite(x0)) {
    const double spread = ((x1 - x0) / link + 1.0) * ((y1 - y0) / link + 1.0);
    if (spread > max_cells) cell = link * std::sqrt(spread / max_cells);
  }
  const auto nx = std::isfinite(x0) ? static_cast<long>((x1 - x0) / cell) + 1 : 1L;
  const auto ny = std::isfinite(y0) ? static_cast<long>((y1 - y0) / cell) + 1 : 1L;
  // A point that is not finite has no cell and links to nothing.
  std::vector<long> cell_of(n, -1);
  std::vector<int> cell_start(static_cast<std::size_t>(nx * ny) + 1, 0);
  for (int i = 0; i < n; ++i) {
    if (!finite(pts[i])) continue;
    const long cx = std::min(nx - 1, static_cast<long>((pts[i].x - x0) / cell));
    const long cy = std::min(ny - 1, static_cast<long>((pts[i].y - y0) / cell));
    cell_of[i] = cy * nx + cx;
    ++cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
  std::vector<int> sorted(static_cast<std::size_t>(cell_start.back()));
  {
    std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
    for (int i = 0; i < n; ++i)
      if (cell_of[i] >= 0) sorted[fill[cell_of[i]]++] = i;
  }
  // Each pair is looked at once: within a cell from its lower-numbered point, across cells from the cell whose
  // neighbour lies ahead of it (right, or in the row above).
  DisjointSets sets(n);
  const double link2 = link * link;
  auto linkTo = [&](int i, long cell, bool same_cell) {
    for (int k = cell_start[cell]; k < cell_start[cell + 1]; ++k) {
      const int j = sorted[k];
      if (same_cell && j <= i) continue;
      const double ddx = pts[j].x - pts[i].x, ddy = pts[j].y - pts[i].y;
      if (ddx * ddx + ddy * ddy < link2) sets.unite(i, j);
    }
  };
  for (int i = 0; i < n; ++i) {
    if (cell_of[i] < 0) continue;
    const long cx = cell_of[i] % nx, cy = cell_of[i] / nx;
    linkTo(i, cell_of[i], true);
    if (cx + 1 < nx) linkTo(i, cell_of[i] + 1, false);
    if (cy + 1 < ny)
      for (long xx = std::max(0L, cx - 1); xx <= std::min(nx - 1, cx + 1); ++xx) linkTo(i, (cy + 1) * nx + xx, false);
  }
  std::vector<int> size(n, 0);
  for (int i = 0; i < n; ++i) ++size[sets.find(i)];
  const int biggest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  for (int i = 0; i < n; ++i) in[i] = sets.find(i) == biggest;
  return in;
}

}  // namespace

double distanceToPolyline(Vec2 p, const std::vector<Vec2>& line) {
  double best = INFINITY;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec2 a = line[k], b = line[k + 1];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double len2 = ex * ex + ey * ey;
    double s = len2 > 0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2 : 0.0;
    s = std::clamp(s, 0.0, 1.0);
    const double dx = p.x - (a.x + s * ex), dy = p.y - (a.y + s * ey);
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}

SampleMeasures measureParticles(const ParticleSample& sample, const Probes& probes) {
  SampleMeasures m;
  const double l0 = sample.spacing;
  const double area = l0 * l0;
  const auto& pos = sample.position;
  const std::size_t n = pos.size();
  m.fluid_volume = static_cast<double>(n) * area;
  if (n == 0) return m;

  // The main body is looked for outside the reservoir, so that the water that has overflowed never takes its place
  // and the run-up tip stays on the bed while water is there.
  std::vector<Vec2> outside;
  std::vector<std::size_t> index_of;
  for (std::size_t i = 0; i < n; ++i)
    if (!probes.reservoir || !probes.reservoir->contains(pos[i])) {
      outside.push_back(pos[i]);
      index_of.push_back(i);
    }
  std::vector<bool> main(n, false);
  const std::vector<bool> cluster = largestCluster(outside, 2.0 * l0);
  for (std::size_t k = 0; k < outside.size(); ++k) main[index_of[k]] = cluster[k];
  double front = -INFINITY, top = -INFINITY;
  std::size_t in_main = 0;
  for (std::size_t i = 0; i < n; ++i) {
    m.sand_volume += area * sample.sand_share[i];
    if (probes.reservoir && probes.reservoir->contains(pos[i])) {
      m.overflow_volume += area;
      m.overflow_sand_volume += area * sample.sand_share[i];
    }
    if (!main[i]) continue;
    ++in_main;
    // Only a particle beyond the front so far can move it: the distance to the bed is asked of those alone.
    if (pos[i].x > front && distanceToPolyline(pos[i], probes.bed) <= l0) front = pos[i].x;
    if (probes.height_x && std::abs(pos[i].x - *probes.height_x) <= l0) top = std::max(top, pos[i].y);
  }
  m.main_body_fraction = static_cast<double>(in_main) / static_cast<double>(n);
  m.front_x = std::isfinite(front) ? front + 0.5 * l0 : 0.0;
  if (probes.height_x && std::isfinite(top)) {
    // Height above the bed directly below the probe.
    double bed_y = probes.bed.front().y;
    for (std::size_t k = 0; k + 1 < probes.bed.size(); ++k) {
      const Vec2 a = probes.bed[k], b = probes.bed[k + 1];
      if (*probes.height_x >= std::min(a.x, b.x) && *probes.height_x <= std::max(a.x, b.x) && b.x != a.x) {
        bed_y = a.y + (b.y - a.y) * (*probes.height_x - a.x) / (b.x - a.x);
        break;
      }
    }
    m.height_left = top + 0.5 * l0 - bed_y;
  }
  return m;
}

std::string particleSeriesColumns(double t, const SampleMeasures& m) {
  return fmt::format("{:.6f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}", t, m.front_x, m.overflow_volume,
                     m.overflow_sand_volume, m.height_left, m.fluid_volume);
}

}  // namespace mpsv::compare
