// Front, column height and overflow for particle data (see definitions.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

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

// Label of the largest cluster of points linked closer than `link`; one entry per point.
std::vector<bool> largestCluster(const std::vector<Vec2>& pts, double link) {
  const int n = static_cast<int>(pts.size());
  std::vector<bool> in(n, false);
  if (n == 0) return in;
  auto key = [link](Vec2 p) {
    const auto ix = static_cast<std::int64_t>(std::floor(p.x / link));
    const auto iy = static_cast<std::int64_t>(std::floor(p.y / link));
    return std::pair{ix, iy};
  };
  auto hash = [](std::int64_t ix, std::int64_t iy) { return (ix * 73856093) ^ (iy * 19349663); };
  std::unordered_multimap<std::int64_t, int> grid;
  grid.reserve(2 * n);
  for (int i = 0; i < n; ++i) {
    auto [ix, iy] = key(pts[i]);
    grid.emplace(hash(ix, iy), i);
  }
  DisjointSets sets(n);
  const double link2 = link * link;
  for (int i = 0; i < n; ++i) {
    auto [ix, iy] = key(pts[i]);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        auto range = grid.equal_range(hash(ix + dx, iy + dy));
        for (auto it = range.first; it != range.second; ++it) {
          const int j = it->second;
          if (j <= i) continue;
          const double ddx = pts[j].x - pts[i].x, ddy = pts[j].y - pts[i].y;
          if (ddx * ddx + ddy * ddy < link2) sets.unite(i, j);
        }
      }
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
    if (distanceToPolyline(pos[i], probes.bed) <= l0) front = std::max(front, pos[i].x);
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
