// Front, column height and overflow for cell data (interFoam), with the definitions of definitions.hpp.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "compare/definitions.hpp"

namespace mpsv::compare {
namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Flags the cells of the largest (by water volume) face-connected set of cells with alpha >= 0.5 outside the
// reservoir region (the overflowed water never takes the main body's place).
std::vector<bool> mainBody(const CellSample& s, const Probes& probes, double& main_volume) {
  const int n = static_cast<int>(s.alpha.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto wet = [&](int c) { return s.alpha[c] >= 0.5 && !(probes.reservoir && probes.reservoir->contains(s.centre[c])); };
  for (auto [a, b] : s.links) {
    if (!wet(a) || !wet(b)) continue;
    a = findRoot(parent, a);
    b = findRoot(parent, b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<double> volume(n, 0.0);
  for (int c = 0; c < n; ++c)
    if (wet(c)) volume[findRoot(parent, c)] += s.alpha[c] * s.area[c];
  std::vector<bool> in(n, false);
  main_volume = 0.0;
  if (n == 0) return in;
  const int best = static_cast<int>(std::max_element(volume.begin(), volume.end()) - volume.begin());
  if (volume[best] <= 0.0) return in;
  main_volume = volume[best];
  for (int c = 0; c < n; ++c) in[c] = wet(c) && findRoot(parent, c) == best;
  return in;
}

// Where alpha falls through 0.5 along a row of cells ordered by coordinate `pos`: the largest such position
// reached from a main-body cell. A main-body cell without a dry neighbour further on (last cell, a gap in the
// row, or a wet cell outside the main body) contributes its far edge.
double lastCrossing(const std::vector<int>& row, const std::vector<double>& pos, const CellSample& s,
                    const std::vector<bool>& main, double h, bool& found) {
  double best = -INFINITY;
  found = false;
  for (std::size_t k = 0; k < row.size(); ++k) {
    const int c = row[k];
    if (!main[c]) continue;
    found = true;
    const bool has_next = k + 1 < row.size() && pos[k + 1] - pos[k] <= 1.5 * h;
    if (has_next) {
      const int d = row[k + 1];
      if (s.alpha[d] < 0.5) {
        const double w = (s.alpha[c] - 0.5) / (s.alpha[c] - s.alpha[d]);
        best = std::max(best, pos[k] + w * (pos[k + 1] - pos[k]));
        continue;
      }
      if (main[d]) continue;  // the body goes on
    }
    best = std::max(best, pos[k] + 0.5 * h);
  }
  return best;
}

// Candidate cells sorted by a coordinate, (coordinate, cell): per window of cells closer than `width` to the window's
// first, the one with the smallest distance. A row of cells along a line, one per grid column or row crossing it.
template <class Distance>
std::vector<int> nearestPerWindow(const std::vector<std::pair<double, int>>& sorted, double width, Distance distance) {
  std::vector<int> picked;
  for (std::size_t k = 0; k < sorted.size();) {
    std::size_t e = k;
    int pick = sorted[k].second;
    while (e < sorted.size() && sorted[e].first - sorted[k].first < width) {
      if (distance(sorted[e].second) < distance(pick)) pick = sorted[e].second;
      ++e;
    }
    picked.push_back(pick);
    k = e;
  }
  return picked;
}

double bedHeightAt(const std::vector<Vec2>& bed, double x) {
  for (std::size_t k = 0; k + 1 < bed.size(); ++k) {
    const Vec2 a = bed[k], b = bed[k + 1];
    if (x >= std::min(a.x, b.x) && x <= std::max(a.x, b.x) && b.x != a.x)
      return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
  }
  return bed.front().y;
}

}  // namespace

SampleMeasures measureCells(const CellSample& s, const Probes& probes) {
  SampleMeasures m;
  const std::size_t n = s.alpha.size();
  const double h = s.cell_size;
  for (std::size_t c = 0; c < n; ++c) {
    const double v = s.alpha[c] * s.area[c];
    m.fluid_volume += v;
    if (probes.reservoir && probes.reservoir->contains(s.centre[c])) m.overflow_volume += v;
  }
  if (n == 0) return m;
  double main_volume = 0.0;
  const std::vector<bool> main = mainBody(s, probes, main_volume);
  m.main_body_fraction = m.fluid_volume > 0 ? main_volume / m.fluid_volume : 0.0;

  // The first cell row along the bed, ordered in x.
  double bed_lo = INFINITY, bed_hi = -INFINITY;
  for (const Vec2& p : probes.bed) {
    bed_lo = std::min(bed_lo, p.x);
    bed_hi = std::max(bed_hi, p.x);
  }
  std::vector<std::pair<double, int>> near;  // (x, cell)
  std::vector<double> dist(n, INFINITY);
  for (std::size_t c = 0; c < n; ++c) {
    const Vec2 p = s.centre[c];
    if (p.x < bed_lo || p.x > bed_hi) continue;
    dist[c] = distanceToPolyline(p, probes.bed);
    if (dist[c] <= h) near.emplace_back(p.x, static_cast<int>(c));
  }
  std::sort(near.begin(), near.end());
  const std::vector<int> row = nearestPerWindow(near, 0.5 * h, [&](int c) { return dist[c]; });
  std::vector<double> xs;
  for (int c : row) xs.push_back(s.centre[c].x);
  bool found = false;
  const double front = lastCrossing(row, xs, s, main, h, found);
  m.front_x = found ? front : 0.0;

  if (probes.height_x) {
    const double hx = *probes.height_x;
    // The cells within h of the line x = hx, per row (centres closer than h/2 in y) the one nearest it: the column
    // next to the wall on a grid of the scene's axes, and on a turned grid (foam.grid_along) too.
    std::vector<std::pair<double, int>> col;
    for (std::size_t c = 0; c < n; ++c)
      if (std::abs(s.centre[c].x - hx) <= h) col.emplace_back(s.centre[c].y, static_cast<int>(c));
    std::sort(col.begin(), col.end());
    const std::vector<int> cells = nearestPerWindow(col, 0.5 * h, [&](int c) { return std::abs(s.centre[c].x - hx); });
    std::vector<double> ys;
    for (int c : cells) ys.push_back(s.centre[c].y);
    const double top = lastCrossing(cells, ys, s, main, h, found);
    if (found) m.height_left = top - bedHeightAt(probes.bed, hx);
  }
  return m;
}

}  // namespace mpsv::compare
