// mpsverify verify SCENE --out DIR [--set key=value ...] [--np N] [--force] [--junit FILE] [--baseline FILE]
// Runs both codes and the comparison: DIR/mps, DIR/foam, DIR/report. Each stage is this program's own
// subcommand, run as a child process so that each keeps its progress display and exit status.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "app/command.hpp"
#include "app/common.hpp"
#include "compare/junit.hpp"

namespace mpsv::app {
namespace {

struct VerifyOptions {
  SceneOptions scene;
  std::string out;
  int np = 1;
  bool force = false;
  bool quiet = false;
  std::string uncertainty;  // a study's cost.json, passed on to compare
  std::string junit;        // passed on to compare
  std::string baseline;     // passed on to compare
};

int stage(const std::string& name, const std::string& command) {
  fmt::print("== {}\n", name);
  std::fflush(stdout);
  return runShell(command);
}

int runVerify(const VerifyOptions& o) {
  namespace fs = std::filesystem;
  o.scene.load();  // bad input stops here, before any work
  if (fs::exists(o.out) && !fs::is_empty(o.out) && !o.force)
    throw std::runtime_error(
        fmt::format("{}: output directory exists and is not empty; pass --force to overwrite it", o.out));
  if (!o.junit.empty() && fs::exists(o.junit) && !o.force)
    throw std::runtime_error(fmt::format("--junit {}: the file exists; add --force to overwrite it", o.junit));
  fs::create_directories(o.out);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::string sets;
  for (const auto& s : o.scene.sets) sets += " --set " + shellQuote(s);
  const std::string common = shellQuote(o.scene.scene) + sets + " --force" + (o.quiet ? " --quiet" : "");
  const fs::path out = o.out;
  // A code that fails leaves CI a JUnit file that says which one, as the comparison would have.
  auto failed = [&](const std::string& code, int rc) {
    if (!o.junit.empty())
      std::ofstream(o.junit) << compare::junitRunFailure(
          o.scene.load().name, code,
          fmt::format("the {} run ended with status {}; its output is in {}", code, rc,
                      (out / (code == "mps" ? "mps" : "foam")).string()));
    return rc;
  };
  if (int rc =
          stage("MPS", fmt::format("{} mps {} --out {}", shellQuote(self), common, shellQuote((out / "mps").string())));
      rc != 0)
    return failed("mps", rc);
  if (int rc = stage("interFoam", fmt::format("{} foam {} --np {} --out {}", shellQuote(self), common, o.np,
                                              shellQuote((out / "foam").string())));
      rc != 0)
    return failed("interFoam", rc);
  std::string compare_options = o.uncertainty.empty() ? "" : " --uncertainty " + shellQuote(o.uncertainty);
  if (!o.junit.empty()) compare_options += " --junit " + shellQuote(fs::absolute(o.junit).string()) + " --force";
  if (!o.baseline.empty()) compare_options += " --baseline " + shellQuote(fs::absolute(o.baseline).string());
  const int rc = stage("compare", fmt::format("{} compare --scene {}{} --mps {} --foam {} --out {} --force{}",
                                              shellQuote(self), shellQuote(o.scene.scene), sets,
                                              shellQuote((out / "mps").string()), shellQuote((out / "foam").string()),
                                              shellQuote((out / "report").string()), compare_options));
  fmt::print("report: {}\n", (out / "report" / "report.html").string());
  return rc;
}

const RegisterCommand registration{
    "verify", "run a scene through MPS and interFoam and compare them (DIR/mps, DIR/foam, DIR/report)",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<VerifyOptions>();
      o->scene.add(sub);
      sub.add_option("--out", o->out, "output directory")->required();
      sub.add_option("--np", o->np, "MPI processes for interFoam")->capture_default_str();
      sub.add_flag("--force", o->force, "overwrite an existing output directory");
      sub.add_flag("--quiet", o->quiet, "no progress display");
      sub.add_option("--uncertainty", o->uncertainty,
                     "a convergence study's cost.json (study-cost): between-code differences beside the combined "
                     "numerical uncertainty")
          ->check(CLI::ExistingFile);
      sub.add_option("--junit", o->junit,
                     "also write the verdicts as JUnit XML to this file (one testcase per metric)");
      sub.add_option("--baseline", o->baseline,
                     "a baseline (baseline save): report every change since it, fail on drift")
          ->check(CLI::ExistingFile);
      return [o] { return runVerify(*o); };
    }};

}  // namespace
}  // namespace mpsv::app
