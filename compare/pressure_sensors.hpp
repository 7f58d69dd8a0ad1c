// What a wall pressure sensor reads: one definition for particles and one for cells. Both codes write these
// readings to pressure.csv (scene/output_contract.hpp); the comparator reads them from there.
#pragma once

#include <vector>

#include "scene/scene.hpp"

namespace mpsv::compare {

// Particles: the mean pressure of the fluid particles whose centres lie in the sensor's band, that is projected
// onto the face's line within the face and at most `band` (probes.pressure_band l0) from that line. Wall and
// dummy particles do not count: their pressure is an artefact of the wall treatment, which is what the schemes
// differ in. A sensor with no particle in its band is dry and reads 0.
double particleSensorPressure(const PressureSensor& sensor, const std::vector<Vec2>& position,
                              const std::vector<double>& pressure, double band);

// The boundary faces of a 2D mesh that a sensor may cover, per unit width: centre, length (face area / depth)
// and the gauge pressure on the face (p minus the atmosphere's p).
struct WallFaces {
  std::vector<Vec2> centre;
  std::vector<double> length;
  std::vector<double> pressure;
};

// Cells: the mean gauge pressure over the part of the boundary that the face covers, each boundary face
// weighted by the length of its overlap with the face. A boundary face counts when its centre lies within a
// quarter of its length of the face's line (a face of the adjoining wall, half a cell off it, does not). A face
// that covers no boundary face reads 0.
double cellSensorPressure(const PressureSensor& sensor, const WallFaces& faces);

// The length of the overlap of one boundary face (centre, length) with the sensor's face, as cellSensorPressure
// weighs it: 0 for a face that does not count, and for one that only touches an end of the sensor's face (an
// overlap below 1e-6 of its length, the rounding error of the coordinates). The interFoam case selects its sensor
// zones with it.
double coveredLength(const PressureSensor& sensor, Vec2 centre, double length);

}  // namespace mpsv::compare
