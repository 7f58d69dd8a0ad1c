// mpsverify measure SCENE --particles FILE --l0 L --out DIR: another particle code's output measured with this
// suite's definitions (compare/definitions.hpp), written as a run directory (series.csv, run.json) that `metrics`
// and `compare` read like an MPS run. FILE is a CSV with a header naming at least t, x and y: one row per fluid
// particle and output time, the times non-decreasing; an optional sand_share column (0..1) carries the sand.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/command.hpp"
#include "app/common.hpp"
#include "compare/definitions.hpp"
#include "compare/series.hpp"
#include "scene/output_contract.hpp"

namespace mpsv::app {
namespace {
namespace fs = std::filesystem;

struct MeasureOptions {
  SceneOptions scene;
  std::string particles;
  double l0 = 0.0;
  std::string out;
  std::string code = "particles";
  double wall_seconds = -1.0;
  long steps = -1;
  bool force = false;
};

int measure(const MeasureOptions& o) {
  const Scene scene = o.scene.load();
  if (!(o.l0 > 0.0)) throw SceneError(fmt::format("--l0: expected the particle spacing in metres (> 0), got {}", o.l0));
  const compare::Table table = compare::readCsv(o.particles);
  const auto& t = table.at("t");
  const auto& x = table.at("x");
  const auto& y = table.at("y");
  const std::vector<double>* sand = table.has("sand_share") ? &table.at("sand_share") : nullptr;
  if (t.empty()) throw std::runtime_error(fmt::format("{}: no particle rows", o.particles));
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] < t[k - 1])
      throw std::runtime_error(fmt::format("{}: data row {}: t = {} after t = {}; expected non-decreasing times",
                                           o.particles, k + 1, t[k], t[k - 1]));

  claimOutputDirectory(o.out, o.force);
  const fs::path dir = o.out;
  std::ofstream series(dir / contract::kSeriesFile);
  series << contract::seriesHeader("particles");
  long outputs = 0, largest = 0;
  for (std::size_t begin = 0; begin < t.size();) {
    std::size_t end = begin;
    compare::ParticleSample sample;
    sample.spacing = o.l0;
    while (end < t.size() && t[end] == t[begin]) {
      sample.position.push_back({x[end], y[end]});
      sample.sand_share.push_back(sand ? (*sand)[end] : 0.0);
      ++end;
    }
    const auto m = compare::measureParticles(sample, scene.probes);
    series << compare::particleSeriesColumns(t[begin], m) << ',' << end - begin << '\n';
    largest = std::max<long>(largest, static_cast<long>(end - begin));
    ++outputs;
    begin = end;
  }
  nlohmann::json run = {{contract::field::kCode, o.code},
                        {contract::field::kScene, scene.name},
                        {contract::field::kStatus, contract::kCompleted},
                        {contract::field::kElements, largest},
                        {"l0", o.l0},
                        {"outputs", outputs},
                        {"end_time", t.back()},
                        {"measured_from", fs::absolute(o.particles).string()}};
  run[contract::field::kSteps] = o.steps >= 0 ? nlohmann::json(o.steps) : nlohmann::json(nullptr);
  run[contract::field::kWallSeconds] = o.wall_seconds >= 0 ? nlohmann::json(o.wall_seconds) : nlohmann::json(nullptr);
  std::ofstream(dir / contract::kRunFile) << run.dump(2) << "\n";
  fmt::print("measure: {} outputs of up to {} particles from {}; series in {}\n", outputs, largest, o.particles,
             (dir / contract::kSeriesFile).string());
  return 0;
}

const RegisterCommand registration{
    "measure", "measure another particle code's output (CSV of t, x, y) with this suite's definitions",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<MeasureOptions>();
      o->scene.add(sub);
      sub.add_option("--particles", o->particles, "CSV with columns t, x, y [, sand_share]: fluid particles")
          ->required()
          ->check(CLI::ExistingFile);
      sub.add_option("--l0", o->l0, "the particle spacing [m]")->required();
      sub.add_option("--out", o->out, "output run directory (series.csv, run.json)")->required();
      sub.add_option("--code", o->code, "the code's name in run.json and the reports")->capture_default_str();
      sub.add_option("--wall-seconds", o->wall_seconds, "the code's wall time, recorded in run.json");
      sub.add_option("--steps", o->steps, "the code's time steps, recorded in run.json");
      sub.add_flag("--force", o->force, "overwrite an existing output directory");
      return [o] { return measure(*o); };
    }};

}  // namespace
}  // namespace mpsv::app
