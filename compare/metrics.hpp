// The comparator's metrics: each code against the experiment, and the two codes against each other.
// Every metric has a value, the scene's tolerance (if the scene sets one) and pass/fail.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/front_arrival.hpp"
#include "compare/series.hpp"
#include "scene/scene.hpp"

namespace mpsv::compare {

// One code's run directory: series.csv and run.json.
struct RunData {
  std::string code;  // "mps" or "interFoam"
  std::filesystem::path dir;
  Table series;
  nlohmann::json run;
};
RunData readRun(const std::filesystem::path& dir);

struct Metric {
  Metric(std::string name_, std::string code_, double value_, std::optional<double> tolerance_,
         std::string description_, std::string probe_ = "")
      : name(std::move(name_)),
        code(std::move(code_)),
        value(value_),
        tolerance(tolerance_),
        description(std::move(description_)),
        probe(std::move(probe_)) {}
  std::string name;  // a tolerance key of the scene (knownToleranceKeys) or an informative name
  std::string code;  // "mps", "interFoam" or "mps vs interFoam"
  double value = 0.0;
  std::optional<double> tolerance;
  std::string description;
  std::string probe;  // the pressure sensor a metric belongs to; empty for the others
  // Between-code metrics with a convergence study: the combined numerical uncertainty in the metric's units.
  std::optional<double> uncertainty;
  std::string uncertainty_note;  // where it comes from, or why there is none
  bool pass() const { return !tolerance || value <= *tolerance; }
  std::optional<bool> withinUncertainty() const {
    return uncertainty ? std::optional<bool>(value <= *uncertainty) : std::nullopt;
  }
};

struct Comparison {
  std::vector<Metric> metrics;
  std::vector<std::pair<std::string, ArrivalErrors>> arrivals;  // per code, when the scene has a reference
  bool passed() const;
  nlohmann::json toJson() const;
};

// The fluid volume history of a run (series column fluid_volume).
const std::vector<double>& fluidVolume(const RunData& run);
// max |V(t) - V(0)| / V(0).
double volumeBalance(const std::vector<double>& volume);

// Relative difference of a's column against b's over a's times within [t0, t1] (b interpolated linearly),
// relative to |b|; rms and max.
struct Difference {
  double rms = 0.0, max = 0.0;
  int samples = 0;
};
Difference relativeDifference(const Table& a, const Table& b, const std::string& column, double t0, double t1);

Comparison compareRuns(const Scene& scene, const RunData& mps, const RunData& foam);

// The scene's tolerance of a metric; none where [tolerances] does not set it.
std::optional<double> toleranceOf(const Scene& scene, const std::string& key);

}  // namespace mpsv::compare
