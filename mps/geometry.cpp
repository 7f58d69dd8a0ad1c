#include "mps/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>


namespace mpsv::mps {
namespace {

Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// Hash grid of accepted points, to drop candidates that duplicate one.
class PointSet {
 public:
  explicit PointSet(double cell) : h_(cell) {}
  bool near(Vec2 p, double dist) const {
    const auto [cx, cy] = key(p);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find(hash(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const Vec2& q : it->second)
          if (std::hypot(q.x - p.x, q.y - p.y) < dist) return true;
      }
    return false;
  }
  void add(Vec2 p) {
    const auto [cx, cy] = key(p);
    cells_[hash(cx, cy)].push_back(p);
  }

 private:
  std::pair<long, long> key(Vec2 p) const {
    return {static_cast<long>(std::floor(p.x / h_)), static_cast<long>(std::floor(p.y / h_))};
  }
  static long hash(long x, long y) { return x * 1000003L + y; }
  double h_;
  std::unordered_map<long, std::vector<Vec2>> cells_;
};

}  // namespace

WallGeometry::WallGeometry(const std::vector<Wall>& walls) {
  for (std::size_t w = 0; w < walls.size(); ++w) {
    polylines_.push_back(walls[w].points);
    const auto& pts = walls[w].points;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const Vec2 e = sub(pts[k + 1], pts[k]);
      const double len = std::hypot(e.x, e.y);
      segments_.push_back({pts[k], pts[k + 1], {-e.y / len, e.x / len}, static_cast<int>(w)});
    }
  }
}

WallGeometry::Proximity WallGeometry::nearest(Vec2 p) const {
  // Nearest point over all segments; at a shared vertex the sign comes from the pseudo-normal (the sum of the
  // two segments' normals), which is exact for polylines in 2D.
  // A segment whose squared distance exceeds the best one's by more than their round-off is passed over before its
  // hypot: hypot would have put it behind the best too.
  Proximity best{INFINITY, {0.0, 1.0}};
  double best_squared = INFINITY;
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    const Segment& seg = segments_[s];
    const Vec2 e = sub(seg.b, seg.a);
    const double t = std::clamp(dot(sub(p, seg.a), e) / dot(e, e), 0.0, 1.0);
    const Vec2 c{seg.a.x + t * e.x, seg.a.y + t * e.y};
    const double dx = p.x - c.x, dy = p.y - c.y;
    if (dx * dx + dy * dy > best_squared * (1.0 + 1e-9)) continue;
    const double d = std::hypot(dx, dy);
    if (d >= std::abs(best.distance)) continue;
    Vec2 pseudo = seg.normal;
    if (t <= 0.0 && s > 0 && segments_[s - 1].wall == seg.wall)
      pseudo = {pseudo.x + segments_[s - 1].normal.x, pseudo.y + segments_[s - 1].normal.y};
    if (t >= 1.0 && s + 1 < segments_.size() && segments_[s + 1].wall == seg.wall)
      pseudo = {pseudo.x + segments_[s + 1].normal.x, pseudo.y + segments_[s + 1].normal.y};
    const double sign = dx * pseudo.x + dy * pseudo.y >= 0.0 ? 1.0 : -1.0;
    // The normal points from the wall into the fluid: along p - c outside the solid, against it inside.
    const Vec2 normal = d > 0.0 ? Vec2{sign * dx / d, sign * dy / d} : seg.normal;
    best = {sign * d, normal};
    best_squared = d * d;
  }
  return best;
}

bool WallGeometry::crosses(Vec2 a, Vec2 b) const {
  const Vec2 d = sub(b, a);
  for (const Segment& seg : segments_) {
    const Vec2 e = sub(seg.b, seg.a);
    const double denom = cross(d, e);
    if (denom == 0.0) continue;
    const Vec2 q = sub(seg.a, a);
    const double t = cross(q, e) / denom;  // along the path
    const double u = cross(q, d) / denom;  // along the segment
    if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0) return true;
  }
  return false;
}

void addWallParticles(const Scene& scene, const WallGeometry& geometry, Particles& particles) {
  const double l0 = scene.mps.l0;
  const int layers = scene.mps.wall_layers;
  struct Candidate {
    Vec2 p;
    double depth;
    int wall;
  };
  std::vector<Candidate> candidates;
  for (const auto& seg : geometry.segments()) {
    const Vec2 e = sub(seg.b, seg.a);
    const double len = std::hypot(e.x, e.y);
    const int m = std::max(1, static_cast<int>(std::lround(len / l0)));
    const double ds = len / m;
    const Vec2 t{e.x / len, e.y / len};
    for (int k = -layers; k < m + layers; ++k)
      for (int q = 0; q < layers; ++q) {
        const double s = (k + 0.5) * ds, off = (q + 0.5) * l0;
        const Vec2 p{seg.a.x + s * t.x - off * seg.normal.x, seg.a.y + s * t.y - off * seg.normal.y};
        const double sd = geometry.signedDistance(p);
        if (sd < 0.0 && -sd < layers * l0) candidates.push_back({p, -sd, seg.wall});
      }
  }
  // Shallow first, so that the layers next to the fluid are complete and deeper ones only fill in.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.depth < b.depth; });
  PointSet accepted(l0);
  for (const Candidate& c : candidates) {
    if (accepted.near(c.p, 0.75 * l0)) continue;
    accepted.add(c.p);
    const bool carries = c.depth < scene.walls[c.wall].pressure_layers * l0;
    particles.add(carries ? Kind::Wall : Kind::Dummy, c.p.x, c.p.y, scene.water.density, kWater);
  }
}

void addFluidParticles(const Scene& scene, const WallGeometry& geometry, Particles& particles) {
  const double l0 = scene.mps.l0;
  const double clearance = 0.5 * l0 * (1.0 - 1e-6);
  if (scene.column) {
    const Column& c = *scene.column;
    const int nx = static_cast<int>(std::lround(c.width / l0));
    const int ny = static_cast<int>(std::lround(c.height / l0));
    const std::size_t first = particles.size();
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec2 p{c.x + (i + 0.5) * l0, c.y + (j + 0.5) * l0};
        if (geometry.signedDistance(p) >= clearance)
          particles.add(Kind::Fluid, p.x, p.y, scene.water.density, kWater);
      }
    // Exactly round(gamma N) sand particles, placed at random (Fisher-Yates on mt19937_64, whose output the
    // standard fixes, so the placement is the same on every platform).
    const std::size_t count = particles.size() - first;
    if (c.sand_as_fraction) {  // every particle a mixture of grain volume fraction c (the sand_drift effect)
      for (std::size_t k = first; k < particles.size(); ++k)
        particles.rho[k] = (1.0 - c.sand_fraction) * scene.water.density + c.sand_fraction * scene.sand.density;
    }
    const auto sand = c.sand_as_fraction
                          ? std::size_t{0}
                          : static_cast<std::size_t>(std::llround(c.sand_fraction * static_cast<double>(count)));
    std::vector<std::size_t> order(count);
    for (std::size_t k = 0; k < count; ++k) order[k] = first + k;
    std::mt19937_64 rng(c.seed);
    for (std::size_t k = 0; k < sand; ++k) {
      const std::size_t pick = k + static_cast<std::size_t>(rng() % (count - k));
      std::swap(order[k], order[pick]);
      particles.material[order[k]] = kSand;
      particles.rho[order[k]] = scene.sand.density;
    }
  }
  for (const Pool& pool : scene.pools) {
    const double y_low = scene.domain.min.y;
    const auto i0 = static_cast<long>(std::ceil(pool.x_min / l0 - 0.5));
    const auto i1 = static_cast<long>(std::floor(pool.x_max / l0 - 0.5));
    const auto j0 = static_cast<long>(std::ceil(y_low / l0 - 0.5));
    const auto j1 = static_cast<long>(std::floor(pool.level / l0 - 0.5 + 1e-9));
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        const Vec2 p{(i + 0.5) * l0, (j + 0.5) * l0};
        if (!scene.domain.contains(p) || geometry.signedDistance(p) < clearance) continue;
        if (scene.column && p.x >= scene.column->x && p.x <= scene.column->x + scene.column->width &&
            p.y >= scene.column->y && p.y <= scene.column->y + scene.column->height)
          continue;  // the column is already there
        particles.add(Kind::Fluid, p.x, p.y, scene.water.density, kWater);
      }
  }
  if (scene.mps.initial_jitter > 0.0) {
    // The shift is made from mt19937_64's bits directly (53 of them, uniform in [0, 1)), not by a standard
    // distribution, whose algorithm the standard leaves open: the same seed gives the same start everywhere.
    const double a = scene.mps.initial_jitter * l0;
    std::mt19937_64 rng(scene.mps.jitter_seed);
    const auto shift = [&] { return a * (2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0); };
    for (std::size_t i = particles.firstFluid(); i < particles.size(); ++i) {
      particles.x[i] += shift();
      particles.y[i] += shift();
    }
  }
}

}  // namespace mpsv::mps
