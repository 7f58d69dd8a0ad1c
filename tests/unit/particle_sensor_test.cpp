// The particle pressure sensor (compare/pressure_sensors.hpp) on hand-placed particles with analytic pressures.
#include <gtest/gtest.h>

#include <cmath>

#include "compare/pressure_sensors.hpp"

using namespace mpsv;

namespace {

// A lattice of spacing l0 filling [0, width] x [0, depth] (centres half a spacing inside), hydrostatic pressure.
struct Lattice {
  std::vector<Vec2> position;
  std::vector<double> pressure;
};
Lattice hydrostatic(double width, double depth, double l0, double rho_g) {
  Lattice l;
  for (double y = 0.5 * l0; y < depth; y += l0)
    for (double x = 0.5 * l0; x < width; x += l0) {
      l.position.push_back({x, y});
      l.pressure.push_back(rho_g * (depth - y));
    }
  return l;
}

}  // namespace

TEST(ParticleSensor, MeanOfTheBandIsThePressureAtTheFaceCentreInALinearField) {
  const double l0 = 0.01, rho_g = 9810.0;
  const Lattice l = hydrostatic(0.2, 0.1, l0, rho_g);
  // The face covers the rows with centres 0.035 .. 0.065 symmetrically: the mean is the value at 0.05.
  const PressureSensor sensor{"s", {0.2, 0.03}, {0.2, 0.07}, {}};
  EXPECT_NEAR(compare::particleSensorPressure(sensor, l.position, l.pressure, 2 * l0), rho_g * 0.05, 1e-9);
  // The band: only the columns within 2 l0 of the wall count; with a pressure that grows away from the wall the
  // reading is the band's mean.
  std::vector<double> by_x(l.position.size());
  for (std::size_t i = 0; i < by_x.size(); ++i) by_x[i] = 0.2 - l.position[i].x;
  EXPECT_NEAR(compare::particleSensorPressure(sensor, l.position, by_x, 2 * l0), l0, 1e-12);  // (0.005 + 0.015) / 2
}

TEST(ParticleSensor, AFaceWithNoParticleInItsBandReadsZero) {
  const Lattice l = hydrostatic(0.2, 0.1, 0.01, 9810.0);
  const PressureSensor dry{"dry", {0.2, 0.15}, {0.2, 0.19}, {}};
  EXPECT_EQ(compare::particleSensorPressure(dry, l.position, l.pressure, 0.02), 0.0);
}

TEST(ParticleSensor, ATiltedFaceMeasuresAlongAndAcrossItself) {
  // Particles on the line y = x (p = 1) and one row 0.1 off it (p = 3): a face on y = x with band 0.05 reads 1.
  std::vector<Vec2> position;
  std::vector<double> pressure;
  for (int k = 0; k < 10; ++k) {
    const double s = 0.05 + 0.1 * k;
    position.push_back({s, s});
    pressure.push_back(1.0);
    position.push_back({s - 0.1 / std::sqrt(2.0), s + 0.1 / std::sqrt(2.0)});
    pressure.push_back(3.0);
  }
  const PressureSensor face{"tilted", {0.0, 0.0}, {1.0, 1.0}, {}};
  EXPECT_DOUBLE_EQ(compare::particleSensorPressure(face, position, pressure, 0.05), 1.0);
  EXPECT_DOUBLE_EQ(compare::particleSensorPressure(face, position, pressure, 0.15), 2.0);
}
