// pressure.csv from the p fields of an interFoam case, and its cross-check (see pressure_series.hpp).
#include "foam_cases/pressure_series.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "compare/foam_case.hpp"
#include "compare/pressure_sensors.hpp"
#include "foam_cases/case_writer.hpp"
#include "foam_cases/series.hpp"
#include "scene/output_contract.hpp"

namespace mpsv::foam {
namespace fs = std::filesystem;
namespace {

using compare::foam::CaseReader;
using compare::foam::Patch;

bool isWall(const Patch& p) { return p.type == "wall"; }
bool isAtmosphere(const Patch& p) { return p.name == kTopPatch; }

// The length-weighted mean of values over faces.
double faceMean(const std::vector<double>& length, const std::vector<double>& value) {
  double sum = 0.0, total = 0.0;
  for (std::size_t f = 0; f < value.size(); ++f) {
    sum += length[f] * value[f];
    total += length[f];
  }
  return total > 0.0 ? sum / total : NAN;
}

// The wall faces a sensor covers (indices into the wall faces) and how many of them it covers partly.
struct Coverage {
  std::vector<std::size_t> faces;
  int partly = 0;
};

Coverage coverage(const PressureSensor& sensor, const CaseReader::BoundaryFaces& walls) {
  Coverage c;
  for (std::size_t f = 0; f < walls.centre.size(); ++f) {
    const double overlap = compare::coveredLength(sensor, walls.centre[f], walls.length[f]);
    if (overlap <= 0.0) continue;
    c.faces.push_back(f);
    if (overlap < (1.0 - 1e-6) * walls.length[f]) ++c.partly;
  }
  return c;
}

// The length-weighted mean of the faces' values over the covered faces (0 when there are none, as a dry sensor).
double wholeFaceMean(const Coverage& c, const compare::WallFaces& faces) {
  double sum = 0.0, total = 0.0;
  for (const std::size_t f : c.faces) {
    sum += faces.length[f] * faces.pressure[f];
    total += faces.length[f];
  }
  return total > 0.0 ? sum / total : 0.0;
}

// The value of a function object's series at time t (the output times match to the time precision).
std::optional<double> at(const std::vector<std::pair<double, double>>& series, double t) {
  for (const auto& [ft, v] : series)
    if (std::abs(ft - t) <= 1e-7 * std::max(1.0, t)) return v;
  return std::nullopt;
}

}  // namespace

PressureSeries extractPressureSeries(const fs::path& case_dir, const Scene& scene) {
  const CaseReader reader(case_dir);
  const auto walls = reader.boundaryFaces(isWall);
  const auto top = reader.boundaryFaces(isAtmosphere);
  compare::WallFaces faces{walls.centre, walls.length, {}};
  std::vector<Coverage> covered;
  PressureSeries series;
  for (const PressureSensor& sensor : scene.probes.pressure) {
    covered.push_back(coverage(sensor, walls));
    series.coverage.push_back({static_cast<int>(covered.back().faces.size()), covered.back().partly});
  }
  for (const double t : reader.times()) {
    const auto p_wall = reader.boundaryScalar(t, "p", isWall);
    if (p_wall.empty()) continue;  // the start time has no p
    PressureRow row;
    row.t = t;
    row.atmosphere = faceMean(top.length, reader.boundaryScalar(t, "p", isAtmosphere));
    faces.pressure.resize(p_wall.size());
    for (std::size_t f = 0; f < p_wall.size(); ++f) faces.pressure[f] = p_wall[f] - row.atmosphere;
    for (std::size_t k = 0; k < scene.probes.pressure.size(); ++k) {
      row.gauge.push_back(compare::cellSensorPressure(scene.probes.pressure[k], faces));
      row.whole_faces.push_back(wholeFaceMean(covered[k], faces));
    }
    series.rows.push_back(std::move(row));
  }
  if (series.rows.empty())
    throw std::runtime_error(fmt::format(
        "{}: no output time holds p; expected p at every output time (written by the seriesFields function object "
        "of a case whose scene has [[probes.pressure]])",
        case_dir.string()));
  return series;
}

void writePressureCsv(const fs::path& file, const Scene& scene, const PressureSeries& series) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write", file.string()));
  out << "t";
  for (const PressureSensor& sensor : scene.probes.pressure) out << ',' << sensor.name;
  out << '\n';
  for (const PressureRow& r : series.rows) {
    out << fmt::format("{:.8g}", r.t);
    for (const double p : r.gauge) out << fmt::format(",{:.8g}", p);
    out << '\n';
  }
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", file.string()));
}

nlohmann::json pressureCrossCheck(const fs::path& case_dir, const Scene& scene, const PressureSeries& series) {
  const auto atmosphere = readFunctionObject(case_dir, kAtmospherePressure, "surfaceFieldValue.dat", 0);
  nlohmann::json sensors = nlohmann::json::object();
  double worst = 0.0, worst_whole = 0.0;
  int fewest = static_cast<int>(series.rows.size());
  for (std::size_t k = 0; k < scene.probes.pressure.size(); ++k) {
    const PressureSensor& sensor = scene.probes.pressure[k];
    const auto zone = readFunctionObject(case_dir, sensorObject(sensor), "surfaceFieldValue.dat", 0);
    double diff = 0.0, diff_whole = 0.0;
    int matched = 0;
    for (const PressureRow& r : series.rows) {
      const auto p = at(zone, r.t), p_atm = at(atmosphere, r.t);
      if (!p || !p_atm) continue;
      diff = std::max(diff, std::abs(*p - *p_atm - r.gauge[k]));
      diff_whole = std::max(diff_whole, std::abs(*p - *p_atm - r.whole_faces[k]));
      ++matched;
    }
    sensors[sensor.name] = {{"times_matched", matched},
                            {"max_abs_difference_pa", diff},
                            {"max_abs_difference_whole_faces_pa", diff_whole},
                            {"faces", series.coverage[k].faces},
                            {"partly_covered_faces", series.coverage[k].partly}};
    worst = std::max(worst, diff);
    worst_whole = std::max(worst_whole, diff_whole);
    fewest = std::min(fewest, matched);
  }
  return {{"times_matched", fewest},
          {"max_abs_difference_pa", worst},
          {"max_abs_difference_whole_faces_pa", worst_whole},
          {"sensors", sensors},
          {"definition",
           "pressure.csv against the function objects at the output times: areaAverage(p) over each sensor's face "
           "zone (pressure_<name>, the whole faces it covers) minus areaAverage(p) over the atmosphere patch "
           "(atmospherePressure). The zone weighs a partly covered face by its length, pressure.csv by its overlap: "
           "max_abs_difference_whole_faces_pa compares the zone with the same whole-face mean of the fields"}};
}

nlohmann::json writePressureSeries(const fs::path& case_dir, const Scene& scene) {
  const auto series = extractPressureSeries(case_dir, scene);
  writePressureCsv(case_dir / contract::kPressureFile, scene, series);
  return pressureCrossCheck(case_dir, scene, series);
}

}  // namespace mpsv::foam
