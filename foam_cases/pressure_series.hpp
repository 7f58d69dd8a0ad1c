// pressure.csv of an interFoam case (scene/output_contract.hpp): the wall pressure sensors (probes.pressure) read
// from the written p fields with the cell definition (compare/pressure_sensors.hpp, cellSensorPressure), and
// OpenFOAM's own reading of them (the surfaceFieldValue function objects of case_writer.cpp) for the cross-check.
//
// The faces: the boundary faces of every patch of type wall, centres and lengths per unit width (|face area| /
// mesh depth), serial or decomposed (compare/foam_case.hpp).
//
// Gauge pressure: interFoam's p is p_rgh + rho g.(x - hRef) with hRef = 0 (no constant/hRef), so p is not 0 in the
// air. The reference is the area mean of p over the atmosphere patch at the same time (the open top, where p_rgh
// is totalPressure with p0 = 0): gauge = p - mean(p over the atmosphere). In water at rest a wall face at depth d
// below the level then reads rho_w g d + rho_a g (top - level), the air column between the level and the top of
// the mesh included (about 1 Pa for 0.1 m of air).
//
// Times: the output times that hold p in every part (written by the seriesFields function object when the scene
// has sensors). The start time has no p: interFoam computes p from p_rgh in its first step, so the first row is at
// the first output time after the start.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "scene/scene.hpp"

namespace mpsv::foam {

struct PressureRow {
  double t = 0.0;
  std::vector<double> gauge;  // Pa, one per sensor in the scene's order
  // Pa, per sensor: the mean gauge p over the whole faces it covers, as its face zone holds them (the same as gauge
  // when the sensor's ends lie on face ends; a partly covered face weighs its overlap in gauge, its length here).
  std::vector<double> whole_faces;
  double atmosphere = 0.0;  // Pa: the reference, the area mean of p over the atmosphere patch
};

// The wall faces a sensor covers, and how many of them it covers partly (its ends cut them).
struct SensorCoverage {
  int faces = 0;
  int partly = 0;
};

struct PressureSeries {
  std::vector<PressureRow> rows;
  std::vector<SensorCoverage> coverage;  // per sensor in the scene's order
};

// Every output time that holds p. Throws FoamReadError on unreadable files, std::runtime_error when no output time
// holds p (a case written for a scene without sensors).
PressureSeries extractPressureSeries(const std::filesystem::path& case_dir, const Scene& scene);

// Header: t, then one column per sensor named after it.
void writePressureCsv(const std::filesystem::path& file, const Scene& scene, const PressureSeries& series);

// The function objects' readings (each sensor's area mean of p minus the atmosphere's, at the output times)
// against the rows: per sensor the times matched, the largest |difference| in Pa from pressure.csv's reading and
// from the whole-face mean (the reader's own check: it holds where a partly covered face makes the first differ),
// the faces covered and how many of them partly; and the largest over all sensors.
nlohmann::json pressureCrossCheck(const std::filesystem::path& case_dir, const Scene& scene,
                                  const PressureSeries& series);

// The three above: pressure.csv into the case directory (the run directory, beside series.csv); returns the
// cross-check for run.json's "crosscheck" as "wall_pressure". Call only for a scene with sensors.
nlohmann::json writePressureSeries(const std::filesystem::path& case_dir, const Scene& scene);

}  // namespace mpsv::foam
