// The output contract: what every code's run directory holds for the comparator. Both codes' writers and every
// reader use these names (docs/architecture.md, "Output contract").
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace mpsv::contract {

inline constexpr const char* kSeriesFile = "series.csv";  // one row per time.output
inline constexpr const char* kRunFile = "run.json";       // what ran, its cost and its status
// The wall pressure sensors (scenes with [[probes.pressure]]): one row per time.output, the time, then each
// sensor's gauge pressure [Pa] in the scene's order, the column named after the sensor.
inline constexpr const char* kPressureFile = "pressure.csv";

// The first columns of series.csv, in this order, in both codes' files: the time and the measured quantities of
// compare/definitions.hpp. Each code appends its own diagnostics after them.
inline constexpr std::array<const char*, 6> kMeasuredColumns = {
    "t", "front_x", "overflow_volume", "overflow_sand_volume", "height_left", "fluid_volume"};

// The header line of a series: the measured columns, then the code's own (comma-separated, no leading comma).
inline std::string seriesHeader(std::string_view code_columns) {
  std::string header;
  for (const char* c : kMeasuredColumns) {
    if (!header.empty()) header += ',';
    header += c;
  }
  if (!code_columns.empty()) {
    header += ',';
    header.append(code_columns);
  }
  header += '\n';
  return header;
}

// run.json: the fields every code writes.
namespace field {
inline constexpr const char* kCode = "code";  // "mps" or "interFoam"
inline constexpr const char* kScene = "scene";
inline constexpr const char* kStatus = "status";
inline constexpr const char* kSteps = "steps";
inline constexpr const char* kElements = "elements";  // particles or cells
inline constexpr const char* kWallSeconds = "wall_seconds";
}  // namespace field

// The run status: a run that reached time.end writes kCompleted, and that word alone means finished.
inline constexpr const char* kCompleted = "completed";
inline constexpr const char* kFailed = "failed";            // the code stopped with an error
inline constexpr const char* kDiverged = "diverged";        // a divergence check stopped it (MPS)
inline constexpr const char* kInterrupted = "interrupted";  // stopped by a signal; resumable (MPS)

inline bool isCompleted(std::string_view status) { return status == kCompleted; }

}  // namespace mpsv::contract
