// Still water in interFoam: the pressure on the bed against hydrostatic, and the largest speed in the water.
// Shared by the hard case (10 s) and its subset.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "compare/foam_case.hpp"
#include "scene/scene.hpp"
#include "tests/foam/foam_test_util.hpp"

namespace mpsv::foamhard {

struct BedPressure {
  double relative_error = NAN;  // sum p / sum p_hydrostatic - 1 over the bed cells and the times used
  int times = 0;                // snapshots with p that were used
  int cells = 0;                // bed cells (the bottom row under water)
};

// The bottom row of cells under the first pool, time-averaged over the snapshots in [t_from, end]. interFoam's p
// is p_rgh + rho g.x with hRef = 0 and p_rgh = 0 on the open top, so at rest p(y) = rho_w g (level - y) -
// rho_a g level in the water: the air column from the top down to the level is included.
inline BedPressure bedPressure(const std::filesystem::path& case_dir, const Scene& scene, double t_from) {
  const compare::foam::CaseReader reader(case_dir);
  const auto& geo = reader.geometry();
  const double g = std::hypot(scene.gravity.x, scene.gravity.y);
  const double level = scene.pools.at(0).level;
  const double rho_w = scene.water.density, rho_a = scene.foam.air_density;
  double y_bed = INFINITY;
  for (const Vec2 c : geo.centre) y_bed = std::min(y_bed, c.y);
  const double half_cell = 0.5 * scene.foam.cell;
  BedPressure b;
  double sum_p = 0.0, sum_h = 0.0;
  for (const double t : reader.times()) {
    if (t < t_from - 1e-9) continue;
    const auto p = reader.scalar(t, "p");
    if (p.empty()) continue;  // an output time with alpha and U only (writeObjects), not a snapshot
    ++b.times;
    b.cells = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec2 c = geo.centre[k];
      if (c.y > y_bed + half_cell || c.x < scene.pools[0].x_min || c.x > scene.pools[0].x_max) continue;
      sum_p += p[k];
      sum_h += rho_w * g * (level - c.y) - rho_a * g * level;
      ++b.cells;
    }
  }
  if (sum_h > 0) b.relative_error = sum_p / sum_h - 1.0;
  return b;
}

// Largest |U| in the water (series.csv's max_speed_water) over the run.
inline double maxWaterSpeed(const std::filesystem::path& case_dir) {
  const auto s = foamtest::readCsv(case_dir / "series.csv");
  double v = 0.0;
  for (double x : s.at("max_speed_water")) v = std::max(v, x);
  return v;
}

}  // namespace mpsv::foamhard
