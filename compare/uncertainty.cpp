#include "compare/uncertainty.hpp"

#include <fmt/format.h>

#include <cmath>

namespace mpsv::compare {
namespace {

// The l0 or cell size of the study's finest run of a code.
std::optional<double> finestSize(const nlohmann::json& study, const std::string& code, const std::string& scalar) {
  const auto& per_code = study["uncertainty"]["per_code"];
  if (!per_code.contains(code) || !per_code[code].contains(scalar)) return std::nullopt;
  std::optional<double> h;
  for (const auto& level : per_code[code][scalar]["ladder"])
    if (!h || level["h"].get<double>() < *h) h = level["h"].get<double>();
  return h;
}

bool sameSize(const nlohmann::json& run, const char* key, std::optional<double> h) {
  return h && run.contains(key) && run[key].is_number() && std::abs(run[key].get<double>() - *h) <= 1e-9 * *h;
}

}  // namespace

std::string studyScalarOf(const std::string& metric) {
  if (metric == "overflow_final_relative") return "overflow_final";
  if (metric == "arrival_mean_difference") return "arrival_mean";
  return "";
}

void attachUncertainty(Comparison& comparison, const nlohmann::json& study, const RunData& mps, const RunData& foam) {
  if (!study.contains("uncertainty"))
    throw std::runtime_error("the study file has no \"uncertainty\" (cost.json of study-cost)");
  const auto& between = study["uncertainty"]["between_codes"];
  for (Metric& m : comparison.metrics) {
    const std::string scalar = studyScalarOf(m.name);
    if (scalar.empty()) continue;
    if (!between.contains(scalar)) {
      m.uncertainty_note = fmt::format("the study has no estimate of {} for both codes", scalar);
      continue;
    }
    const auto& b = between[scalar];
    const auto h_mps = finestSize(study, "mps", scalar), h_foam = finestSize(study, "interFoam", scalar);
    if (!sameSize(mps.run, "l0", h_mps) || !sameSize(foam.run, "cell", h_foam)) {
      m.uncertainty_note =
          fmt::format("the study's uncertainty is that of l0 = {:.4g} m and cell = {:.4g} m, not of these runs",
                      h_mps.value_or(0), h_foam.value_or(0));
      continue;
    }
    // The compared runs are single runs: with replicas, the study's spread of one run applies, not its mean's.
    const char* key = b.contains("combined_uncertainty_one_run") ? "combined_uncertainty_one_run" : "combined_uncertainty";
    if (!b[key].is_number()) {
      m.uncertainty_note = fmt::format("no estimate: a code's ladder gives none for {} (cost.json)", scalar);
      continue;
    }
    // overflow_final_relative is relative to q_foam; the study's uncertainty is absolute.
    double u = b[key].get<double>();
    if (m.name == "overflow_final_relative") u /= std::abs(b["interFoam_finest"].get<double>());
    m.uncertainty = u;
    const int replicas = b.value("mps_replicas", 1);
    m.uncertainty_note =
        replicas > 1 ? fmt::format("sqrt(U_mps^2 + U_foam^2) of {} from the study's GCI and the spread of {} MPS "
                                   "replicas (one run's)",
                                   scalar, replicas)
                     : fmt::format("sqrt(U_mps^2 + U_foam^2) of {} from the study's GCI", scalar);
  }
}

}  // namespace mpsv::compare
