#include "compare/baseline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "scene/output_contract.hpp"

namespace mpsv::compare {
namespace {

constexpr const char* kFormat = "mpsverify baseline 1";

nlohmann::json readJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read the file", file.string()));
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
  }
}

// The final and the largest value of each measured column (the contract's, after the time).
void addSeriesSummaries(const RunData& run, std::vector<Quantity>& out) {
  for (std::size_t c = 1; c < contract::kMeasuredColumns.size(); ++c) {
    const std::string column = contract::kMeasuredColumns[c];
    if (!run.series.has(column) || run.series.rows() == 0) continue;
    const auto& v = run.series.at(column);
    out.push_back({"series " + column + " final", run.code, "", v.back()});
    out.push_back({"series " + column + " max", run.code, "", *std::max_element(v.begin(), v.end())});
  }
}

double resolutionOf(const nlohmann::json& run, const char* key) { return run.value(key, 0.0); }

bool sameResolution(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

}  // namespace

nlohmann::json Baseline::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const Quantity& q : quantities)
    list.push_back({{"name", q.name}, {"code", q.code}, {"probe", q.probe}, {"value", q.value}});
  return {{"format", kFormat},      {"scene", scene},       {"mps_l0", mps_l0},
          {"foam_cell", foam_cell}, {"revision", revision}, {"quantities", list}};
}

Baseline Baseline::fromJson(const nlohmann::json& j, const std::filesystem::path& file) {
  if (!j.is_object() || j.value("format", "") != kFormat)
    throw std::runtime_error(fmt::format("{}: not a baseline (expected \"format\": \"{}\")", file.string(), kFormat));
  Baseline b;
  try {
    b.scene = j.at("scene").get<std::string>();
    b.mps_l0 = j.at("mps_l0").get<double>();
    b.foam_cell = j.at("foam_cell").get<double>();
    b.revision = j.value("revision", "");
    for (const auto& q : j.at("quantities"))
      b.quantities.push_back({q.at("name").get<std::string>(), q.at("code").get<std::string>(), q.value("probe", ""),
                              q.at("value").is_number() ? q.at("value").get<double>() : NAN});
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(
        fmt::format("{}: a baseline with a missing or malformed field: {}", file.string(), e.what()));
  }
  return b;
}

Baseline Baseline::read(const std::filesystem::path& file) { return fromJson(readJson(file), file); }

std::vector<Quantity> quantitiesOf(const Comparison& comparison, const RunData& mps, const RunData& foam) {
  std::vector<Quantity> out;
  for (const Metric& m : comparison.metrics) out.push_back({m.name, m.code, m.probe, m.value});
  addSeriesSummaries(mps, out);
  addSeriesSummaries(foam, out);
  return out;
}

Baseline baselineFromReport(const std::filesystem::path& dir, const std::string& revision) {
  const auto metrics_file = dir / "metrics.json", inputs_file = dir / "compare_inputs.json";
  if (!std::filesystem::exists(metrics_file) || !std::filesystem::exists(inputs_file))
    throw std::runtime_error(
        fmt::format("{}: not a report directory of `mpsverify compare` (expected metrics.json and compare_inputs.json)",
                    dir.string()));
  const nlohmann::json metrics = readJson(metrics_file), inputs = readJson(inputs_file);
  Baseline b;
  b.revision = revision;
  try {
    b.scene = inputs.at("scene").get<std::string>();
    b.mps_l0 = resolutionOf(inputs.at("mps").at("run"), "l0");
    b.foam_cell = resolutionOf(inputs.at("foam").at("run"), "cell");
    for (const auto& m : metrics.at("metrics"))
      b.quantities.push_back({m.at("name").get<std::string>(), m.at("code").get<std::string>(), m.value("probe", ""),
                              m.at("value").is_number() ? m.at("value").get<double>() : NAN});
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: a report with a missing field: {}", dir.string(), e.what()));
  }
  for (const char* code : {"mps", "foam"}) {
    RunData run;
    run.code = inputs.at(code).at("run").value("code", code);
    run.series = readCsv(inputs.at(code).at("series").get<std::string>());
    addSeriesSummaries(run, b.quantities);
  }
  return b;
}

void checkBaselineMatches(const Baseline& b, const std::string& scene, const RunData& mps, const RunData& foam,
                          const std::filesystem::path& file) {
  if (b.scene != scene)
    throw std::runtime_error(
        fmt::format("--baseline {}: a baseline of scene '{}', not of '{}'", file.string(), b.scene, scene));
  const double l0 = resolutionOf(mps.run, "l0"), cell = resolutionOf(foam.run, "cell");
  if (!sameResolution(b.mps_l0, l0))
    throw std::runtime_error(
        fmt::format("--baseline {}: a baseline at mps.l0 = {}, this MPS run has l0 = {}", file.string(), b.mps_l0, l0));
  if (!sameResolution(b.foam_cell, cell))
    throw std::runtime_error(fmt::format("--baseline {}: a baseline at foam.cell = {}, this interFoam run has {}",
                                         file.string(), b.foam_cell, cell));
}

DriftReport checkDrift(const Baseline& baseline, const std::vector<Quantity>& now, const DriftTolerances& drift) {
  DriftReport report;
  std::map<std::string, const Quantity*> current;
  for (const Quantity& q : now) current.emplace(q.key(), &q);
  std::map<std::string, bool> seen;
  for (const Quantity& b : baseline.quantities) {
    DriftEntry e;
    e.baseline = b;
    const auto absolute = drift.absolute.find(b.name);
    e.allowed = absolute != drift.absolute.end() ? absolute->second : drift.relative * std::abs(b.value);
    const auto it = current.find(b.key());
    if (it == current.end())
      e.missing = true;
    else
      e.now = it->second->value;
    seen[b.key()] = true;
    report.entries.push_back(e);
  }
  for (const Quantity& q : now)
    if (!seen.count(q.key())) {
      DriftEntry e;
      e.baseline = q;
      e.baseline.value = NAN;
      e.now = q.value;
      e.added = true;
      report.entries.push_back(e);
    }
  return report;
}

bool DriftReport::passed() const { return failures() == 0; }

int DriftReport::failures() const {
  return static_cast<int>(std::count_if(entries.begin(), entries.end(), [](const DriftEntry& e) { return !e.pass(); }));
}

nlohmann::json DriftReport::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  for (const DriftEntry& e : entries)
    list.push_back({{"name", e.baseline.name},
                    {"code", e.baseline.code},
                    {"probe", e.baseline.probe},
                    {"baseline", number(e.baseline.value)},
                    {"now", e.missing ? nlohmann::json(nullptr) : number(e.now)},
                    {"change", e.missing || e.added ? nlohmann::json(nullptr) : number(e.now - e.baseline.value)},
                    {"allowed", e.added ? nlohmann::json(nullptr) : number(e.allowed)},
                    {"state", e.added     ? "added"
                              : e.missing ? "missing"
                              : e.pass()  ? "unchanged"
                                          : "drift"}});
  return {{"passed", passed()}, {"failures", failures()}, {"quantities", list}};
}

}  // namespace mpsv::compare
