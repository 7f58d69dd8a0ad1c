#include "compare/metrics.hpp"

#include "compare/pressure_metrics.hpp"
#include "scene/output_contract.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

namespace mpsv::compare {

std::optional<double> toleranceOf(const Scene& s, const std::string& key) {
  auto it = s.tolerances.find(key);
  if (it == s.tolerances.end()) return std::nullopt;
  return it->second;
}

RunData readRun(const std::filesystem::path& dir) {
  RunData r;
  r.dir = dir;
  r.series = readCsv(dir / contract::kSeriesFile);
  std::ifstream in(dir / contract::kRunFile);
  if (!in) throw std::runtime_error(fmt::format("{}: no run.json", dir.string()));
  try {
    r.run = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: run.json is not valid JSON: {}", dir.string(), e.what()));
  }
  r.code = r.run.value("code", "unknown");
  return r;
}

const std::vector<double>& fluidVolume(const RunData& run) { return run.series.at("fluid_volume"); }

double volumeBalance(const std::vector<double>& v) {
  double worst = 0.0;
  for (double x : v) worst = std::max(worst, std::abs(x - v.front()) / v.front());
  return worst;
}

Difference relativeDifference(const Table& a, const Table& b, const std::string& column, double t0, double t1) {
  Difference d;
  const auto& ta = a.at("t");
  const auto& va = a.at(column);
  const auto& tb = b.at("t");
  const auto& vb = b.at(column);
  double sum2 = 0.0;
  for (std::size_t k = 0; k < ta.size(); ++k) {
    if (ta[k] < t0 - 1e-12 || ta[k] > t1 + 1e-12 || ta[k] > tb.back() + 1e-12) continue;
    const double ref = interpolate(tb, vb, ta[k]);
    if (ref == 0.0) continue;
    const double rel = (va[k] - ref) / std::abs(ref);
    sum2 += rel * rel;
    d.max = std::max(d.max, std::abs(rel));
    ++d.samples;
  }
  if (d.samples > 0) d.rms = std::sqrt(sum2 / d.samples);
  return d;
}

bool Comparison::passed() const {
  return std::all_of(metrics.begin(), metrics.end(), [](const Metric& m) { return m.pass(); });
}

nlohmann::json Comparison::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& m : metrics) {
    nlohmann::json j = {
        {"name", m.name}, {"code", m.code}, {"value", m.value}, {"description", m.description}, {"probe", m.probe}};
    j["tolerance"] = m.tolerance ? nlohmann::json(*m.tolerance) : nlohmann::json(nullptr);
    j["pass"] = m.tolerance ? nlohmann::json(m.pass()) : nlohmann::json(nullptr);
    j["numerical_uncertainty"] = m.uncertainty ? nlohmann::json(*m.uncertainty) : nlohmann::json(nullptr);
    const auto within = m.withinUncertainty();
    j["within_numerical_uncertainty"] =
        within ? nlohmann::json(*within ? "within" : "outside") : nlohmann::json(nullptr);
    if (!m.uncertainty_note.empty()) j["uncertainty_note"] = m.uncertainty_note;
    list.push_back(j);
  }
  nlohmann::json arrival = nlohmann::json::object();
  for (const auto& [code, e] : arrivals) arrival[code] = e.toJson();
  return {{"passed", passed()}, {"metrics", list}, {"front_arrival", arrival}};
}

Comparison compareRuns(const Scene& scene, const RunData& mps, const RunData& foam) {
  Comparison c;
  const RunData* runs[] = {&mps, &foam};
  if (scene.reference) {
    const Table reference = readCsv(scene.reference->front_csv);
    for (const RunData* r : runs) {
      const auto e = frontArrivalErrors(r->series, reference, scene.reference->length, -scene.gravity.y);
      c.arrivals.emplace_back(r->code, e);
      c.metrics.push_back({"front_arrival_mean", r->code, e.mean_abs, toleranceOf(scene, "front_arrival_mean"),
                           fmt::format("mean |T_sim - T_exp| over the {} Z marks reached (raw, no time shift); "
                                       "mean signed {:+.3f}",
                                       e.reached, e.mean)});
      c.metrics.push_back({"front_arrival_rms", r->code, e.rms, toleranceOf(scene, "front_arrival_rms"),
                           "RMS of T_sim - T_exp over the Z marks reached"});
    }
  }
  for (const RunData* r : runs) {
    c.metrics.push_back({"volume_balance", r->code, volumeBalance(fluidVolume(*r)),
                         toleranceOf(scene, "volume_balance"),
                         "max |V(t) - V(0)| / V(0) of the fluid inside the domain"});
    // interFoam's every-step checks (foam_cases/balance.hpp), informative: run.json of `mpsverify foam`.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (r->run.contains("alpha_bounds")) {
      const auto& a = r->run["alpha_bounds"];
      c.metrics.push_back({"alpha_overshoot", r->code, a.value("overshoot", nan), std::nullopt,
                           fmt::format("how far alpha.water left [0, 1] over {} steps: min {:.3e}, max 1 {:+.3e}",
                                       a.value("steps", 0L), a.value("min", nan), a.value("max", nan) - 1.0)});
    }
    // The reservoir's mixture (compare/reservoir_mixture.hpp), at the run's last output time; cell runs only.
    if (r->series.has("reservoir_mixed_share") && r->series.rows() > 0) {
      const double share = r->series.at("reservoir_mixed_share").back();
      c.metrics.push_back({"reservoir_mixed_share", r->code, share, toleranceOf(scene, "reservoir_mixed_share"),
                           fmt::format("share of the reservoir's water in cells with 0.1 < alpha < 0.9 at t = {:.4g} s",
                                       r->series.at("t").back())});
      if (r->series.has("reservoir_level_volume") && r->series.has("reservoir_level_interface")) {
        const double lv = r->series.at("reservoir_level_volume").back();
        const double li = r->series.at("reservoir_level_interface").back();
        c.metrics.push_back({"reservoir_level_gap", r->code, std::abs(li - lv), toleranceOf(scene, "reservoir_level_gap"),
                             fmt::format("|level of the alpha = 0.5 surface - water volume / width| in the reservoir "
                                         "at t = {:.4g} s: {:.4g} m vs {:.4g} m",
                                         r->series.at("t").back(), li, lv)});
      }
    }
    if (r->run.contains("water_balance")) {
      const auto& w = r->run["water_balance"];
      c.metrics.push_back({"volume_balance_with_outflow", r->code, w.value("max_relative_error", nan), std::nullopt,
                           fmt::format("max |V(t) + Q(t) - V(0)| / V(0) over {} steps, Q the water that left over "
                                       "the open top ({:.3e} of V(0))",
                                       w.value("steps", 0L), w.value("outflow_fraction", nan))});
    }
  }
  const auto& tm = mps.series.at("t");
  const auto& tf = foam.series.at("t");
  const std::string both_codes = mps.code + " vs " + foam.code;
  if (c.arrivals.size() == 2) {
    const auto& a = c.arrivals[0].second;
    const auto& b = c.arrivals[1].second;
    if (a.reached == static_cast<int>(a.z.size()) && b.reached == static_cast<int>(b.z.size()) && a.reached > 0)
      c.metrics.push_back({"arrival_mean_difference", both_codes, std::abs(a.mean - b.mean), std::nullopt,
                           fmt::format("|mean(T_mps - T_exp) - mean(T_foam - T_exp)| over all {} Z marks: {:+.4f} vs "
                                       "{:+.4f}",
                                       a.reached, a.mean, b.mean)});
  }
  double t0 = std::max(tm.front(), tf.front()), t1 = std::min(tm.back(), tf.back());
  if (scene.comparison.front_window) {
    t0 = std::max(t0, scene.comparison.front_window->first);
    t1 = std::min(t1, scene.comparison.front_window->second);
  }
  const std::string both = mps.code + " vs " + foam.code;
  const Difference front = relativeDifference(mps.series, foam.series, "front_x", t0, t1);
  c.metrics.push_back({"front_rms_relative", both, front.rms, toleranceOf(scene, "front_rms_relative"),
                       fmt::format("RMS of (x_mps - x_foam) / x_foam over t in [{:.4g}, {:.4g}] s ({} samples)", t0, t1,
                                   front.samples)});
  c.metrics.push_back({"front_max_relative", both, front.max, toleranceOf(scene, "front_max_relative"),
                       "max |x_mps - x_foam| / x_foam over the same times"});
  if (scene.probes.reservoir) {
    const double t_end = std::min(tm.back(), tf.back());
    const double qm = interpolate(tm, mps.series.at("overflow_volume"), t_end);
    const double qf = interpolate(tf, foam.series.at("overflow_volume"), t_end);
    c.metrics.push_back(
        {"overflow_final_relative", both, qf > 0 ? std::abs(qm - qf) / qf : std::abs(qm - qf),
         toleranceOf(scene, "overflow_final_relative"),
         fmt::format("|q_mps - q_foam| / q_foam at t = {:.4g} s: q_mps = {:.5g}, q_foam = {:.5g} m2", t_end, qm, qf)});
    double sum2 = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < tm.size(); ++k) {
      if (tm[k] > t_end) break;
      const double d = mps.series.at("overflow_volume")[k] - interpolate(tf, foam.series.at("overflow_volume"), tm[k]);
      sum2 += d * d;
      ++n;
    }
    c.metrics.push_back({"overflow_rms_relative", both, (n && qf > 0) ? std::sqrt(sum2 / n) / qf : 0.0,
                         toleranceOf(scene, "overflow_rms_relative"),
                         "RMS of q_mps(t) - q_foam(t), relative to the final q_foam"});
  }
  const auto pressure = pressureMetrics(scene, mps, foam);
  c.metrics.insert(c.metrics.end(), pressure.begin(), pressure.end());
  return c;
}

}  // namespace mpsv::compare
