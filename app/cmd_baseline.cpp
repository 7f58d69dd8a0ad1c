// mpsverify baseline save REPORT_DIR --to FILE [--force]
// Stores a known-good comparison (a report directory of `compare`, or the report/ of a `verify` directory) as a
// baseline: every metric and the series summaries of both runs, with the scene and the resolutions they belong
// to. `compare --baseline FILE` and `verify --baseline FILE` then report each quantity's change since it.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "app/command.hpp"
#include "compare/baseline.hpp"
#include "revision.hpp"

namespace mpsv::app {
namespace {
namespace fs = std::filesystem;

struct BaselineOptions {
  std::string dir, to;
  bool force = false;
};

// A verify directory holds its report in report/.
fs::path reportDirectory(const fs::path& dir) {
  if (fs::exists(dir / "metrics.json")) return dir;
  if (fs::exists(dir / "report" / "metrics.json")) return dir / "report";
  throw std::runtime_error(fmt::format(
      "{}: neither a report directory (metrics.json) nor a verify directory (report/metrics.json)", dir.string()));
}

int saveBaseline(const BaselineOptions& o) {
  if (fs::exists(o.to) && !o.force)
    throw std::runtime_error(fmt::format("--to {}: the file exists; add --force to overwrite it", o.to));
  const compare::Baseline b = compare::baselineFromReport(
      reportDirectory(o.dir), fmt::format("mpsverify {} (git {})", MPSV_VERSION, MPSV_GIT_REVISION));
  if (fs::path(o.to).has_parent_path()) fs::create_directories(fs::path(o.to).parent_path());
  std::ofstream out(o.to);
  out << b.toJson().dump(2) << "\n";
  if (!out) throw std::runtime_error(fmt::format("--to {}: cannot write the file", o.to));
  fmt::print("baseline of {} (mps.l0 = {}, foam.cell = {}): {} quantities in {}\n", b.scene, b.mps_l0, b.foam_cell,
             b.quantities.size(), o.to);
  return 0;
}

const RegisterCommand registration{
    "baseline", "store a known-good comparison as a baseline that later runs are checked against for drift",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<BaselineOptions>();
      auto* save = sub.add_subcommand("save", "store the report directory's metrics and series summaries");
      save->add_option("dir", o->dir, "a report directory of compare, or a verify directory")
          ->required()
          ->check(CLI::ExistingDirectory);
      save->add_option("--to", o->to, "the baseline file (JSON) to write")->required();
      save->add_flag("--force", o->force, "overwrite an existing baseline file");
      sub.require_subcommand(1);
      return [o] { return saveBaseline(*o); };
    }};

}  // namespace
}  // namespace mpsv::app
