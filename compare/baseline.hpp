// Baselines: the numbers of a known-good comparison, stored so that a later run can be checked for drift, a
// change since then, however far inside the fixed tolerances it stays. A baseline holds every metric's value and,
// per code, the final and largest value of each measured series column; it belongs to one scene at one resolution.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/metrics.hpp"

namespace mpsv::compare {

// One stored quantity: a metric (name, code, probe) or a series summary ("series front_x max", code).
struct Quantity {
  std::string name;
  std::string code;
  std::string probe;
  double value = 0.0;
  std::string key() const { return code + " | " + name + (probe.empty() ? "" : " [" + probe + "]"); }
};

struct Baseline {
  std::string scene;
  double mps_l0 = 0.0;     // the MPS run's particle spacing
  double foam_cell = 0.0;  // the interFoam run's cell size
  std::string revision;    // the program that made the runs (mpsverify --version)
  std::vector<Quantity> quantities;

  nlohmann::json toJson() const;
  // Throws std::runtime_error naming the file and what is missing.
  static Baseline fromJson(const nlohmann::json& j, const std::filesystem::path& file);
  // A baseline file; throws std::runtime_error naming the file when it cannot be read, is not JSON or not a
  // baseline.
  static Baseline read(const std::filesystem::path& file);
};

// The quantities of a comparison: its metrics and the series summaries of both runs.
std::vector<Quantity> quantitiesOf(const Comparison& comparison, const RunData& mps, const RunData& foam);

// A baseline from a report directory that `compare` wrote (metrics.json, compare_inputs.json with the runs'
// run.json and series paths).
Baseline baselineFromReport(const std::filesystem::path& report_dir, const std::string& revision);

// The change of every quantity since the baseline. Allowed: |now - baseline| <= the scene's [drift] tolerance of
// the quantity's name (absolute, in its units) where it sets one, otherwise drift.relative * |baseline|. A quantity
// the baseline has and the run lacks is drift; one the run adds is reported without a verdict.
struct DriftEntry {
  Quantity baseline;
  double now = 0.0;
  bool missing = false;  // in the baseline, not in this run
  bool added = false;    // in this run, not in the baseline
  double allowed = 0.0;
  bool pass() const { return added || (!missing && std::abs(now - baseline.value) <= allowed); }
};
struct DriftReport {
  std::vector<DriftEntry> entries;
  bool passed() const;
  int failures() const;
  nlohmann::json toJson() const;
};

// Refuses (std::runtime_error, with the reason) a baseline of another scene or resolution.
void checkBaselineMatches(const Baseline& baseline, const std::string& scene, const RunData& mps, const RunData& foam,
                          const std::filesystem::path& file);
DriftReport checkDrift(const Baseline& baseline, const std::vector<Quantity>& now, const DriftTolerances& drift);

}  // namespace mpsv::compare
