#include "compare/pressure_sensors.hpp"

#include <algorithm>
#include <cmath>

namespace mpsv::compare {
namespace {

// Coordinates of c in the sensor's frame: along the face from `from` (0..length) and across it.
struct FaceFrame {
  Vec2 origin, tangent;
  double length = 0.0;
  explicit FaceFrame(const PressureSensor& s) : origin(s.from) {
    const double dx = s.to.x - s.from.x, dy = s.to.y - s.from.y;
    length = std::hypot(dx, dy);
    tangent = {dx / length, dy / length};
  }
  double along(Vec2 c) const { return (c.x - origin.x) * tangent.x + (c.y - origin.y) * tangent.y; }
  double across(Vec2 c) const { return std::abs((c.x - origin.x) * tangent.y - (c.y - origin.y) * tangent.x); }
};

}  // namespace

double particleSensorPressure(const PressureSensor& sensor, const std::vector<Vec2>& position,
                              const std::vector<double>& pressure, double band) {
  const FaceFrame frame(sensor);
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < position.size(); ++i) {
    const double s = frame.along(position[i]);
    if (s < 0.0 || s > frame.length || frame.across(position[i]) > band) continue;
    sum += pressure[i];
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

double coveredLength(const PressureSensor& sensor, Vec2 centre, double length) {
  const FaceFrame frame(sensor);
  const double half = 0.5 * length;
  if (frame.across(centre) > 0.5 * half) return 0.0;
  const double s = frame.along(centre);
  const double overlap = std::min(s + half, frame.length) - std::max(s - half, 0.0);
  // A face that only touches an end of the sensor's face overlaps it by rounding error: it does not count.
  return overlap > 1e-6 * length ? overlap : 0.0;
}

double cellSensorPressure(const PressureSensor& sensor, const WallFaces& faces) {
  double sum = 0.0, covered = 0.0;
  for (std::size_t f = 0; f < faces.centre.size(); ++f) {
    const double overlap = coveredLength(sensor, faces.centre[f], faces.length[f]);
    if (overlap <= 0.0) continue;  // also keeps the value of a face that does not count out of the sum
    sum += overlap * faces.pressure[f];
    covered += overlap;
  }
  return covered > 0.0 ? sum / covered : 0.0;
}

}  // namespace mpsv::compare
