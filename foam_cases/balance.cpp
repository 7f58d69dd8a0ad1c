// Alpha bounds and water balance from the function objects (see balance.hpp).
#include "foam_cases/balance.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "foam_cases/series.hpp"

namespace mpsv::foam {

double AlphaBounds::overshoot() const { return std::max({0.0, -min, max - 1.0}); }

nlohmann::json AlphaBounds::toJson() const {
  return {{"min", min},
          {"max", max},
          {"min_time", min_time},
          {"max_time", max_time},
          {"overshoot", overshoot()},
          {"steps", steps},
          {"source", "postProcessing/alphaBounds (fieldMinMax, every step)"}};
}

std::optional<AlphaBounds> readAlphaBounds(const std::filesystem::path& case_dir) {
  const auto mins = readFunctionObject(case_dir, "alphaBounds", "fieldMinMax.dat", 0);
  const auto maxs = readFunctionObject(case_dir, "alphaBounds", "fieldMinMax.dat", 1);
  if (mins.empty() || mins.size() != maxs.size()) return std::nullopt;
  AlphaBounds b;
  b.min = INFINITY;
  b.max = -INFINITY;
  for (std::size_t k = 0; k < mins.size(); ++k) {
    if (mins[k].second < b.min) b.min = mins[k].second, b.min_time = mins[k].first;
    if (maxs[k].second > b.max) b.max = maxs[k].second, b.max_time = maxs[k].first;
  }
  b.steps = static_cast<long>(mins.size());
  return b;
}

nlohmann::json WaterBalance::toJson() const {
  return {{"initial_volume", initial},
          {"final_volume", final_volume},
          {"outflow_volume", outflow},
          {"inflow_volume", inflow},
          {"outflow_fraction", outflow_fraction},
          {"max_relative_error", max_error},
          {"max_in_mesh_change", max_change},
          {"final_relative_error", final_error},
          {"steps", steps},
          {"definition",
           "|V(t) + Q(t) - V(0)| / V(0) at every step, V = volIntegrate(alpha.water) (waterVolume), Q = time "
           "integral of the summed alpha flux the solver advanced alpha with (alphaPhi0.water in interFoam, dVf_ per "
           "step in interIsoFoam) over the atmosphere patch (atmosphereOutflow); m2 per unit width"}};
}

std::optional<WaterBalance> readWaterBalance(const std::filesystem::path& case_dir, double initial_volume, double depth,
                                             bool flux_is_volume_per_step) {
  const auto volume = readFunctionObject(case_dir, "waterVolume", "volFieldValue.dat", 0);
  const auto flux = readFunctionObject(case_dir, "atmosphereOutflow", "surfaceFieldValue.dat", 0);
  if (volume.empty() || flux.empty() || !(initial_volume > 0) || !(depth > 0)) return std::nullopt;
  // Outflow and inflow up to each step's time; the flux written at t_k is the one of the step that ended there.
  std::map<double, std::pair<double, double>> through;  // t -> (cumulative out, cumulative in) [m3]
  double t_prev = 0.0, out = 0.0, in = 0.0;
  for (const auto& [t, f] : flux) {
    const double step_volume = flux_is_volume_per_step ? std::abs(f) : std::abs(f) * (t - t_prev);
    (f > 0 ? out : in) += step_volume;
    through[t] = {out, in};
    t_prev = t;
  }
  WaterBalance b;
  b.initial = initial_volume;
  for (const auto& [t, v] : volume) {
    // The same step's outflow: exact time match (both are written at every step), else the last one before.
    auto it = through.upper_bound(t * (1 + 1e-12));
    const auto [q_out, q_in] = it == through.begin() ? std::pair{0.0, 0.0} : std::prev(it)->second;
    const double err = (v + q_out - q_in) / depth - initial_volume;
    b.max_error = std::max(b.max_error, std::abs(err) / initial_volume);
    b.final_error = err / initial_volume;
    b.final_volume = v / depth;
    b.max_change = std::max(b.max_change, std::abs(v / depth - initial_volume) / initial_volume);
    ++b.steps;
  }
  b.outflow = out / depth;
  b.inflow = in / depth;
  b.outflow_fraction = b.outflow / initial_volume;
  return b;
}

}  // namespace mpsv::foam
