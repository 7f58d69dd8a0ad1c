// mpsverify sweep SCENE --vary key=v1,v2,... [--vary ...] --out DIR [--jobs N] [--threads N] [--code mps|foam]
//                [--set ...] [--plan] [--force]
// mpsverify sweep --collect DIR
// A sweep is the cross product of scene values. Its plan, written to DIR before anything runs: sweep.json (the
// scene, the --set values, the axes, every run's name, values, run directory and log), jobs.txt (one
// self-contained /bin/sh command per run; it writes DIR/runs/<name> and DIR/logs/<name>.log) and slurm_array.sh
// (a Slurm job array: task i runs line i). Any engine runs those lines: the built-in runner (--jobs at a time,
// skipping runs that completed), GNU parallel or Slurm; --plan writes the plan and stops. Collecting reads only
// sweep.json and the run directories, so the runs of every engine give the same DIR/results.csv (the varied
// values, the run's status word, its last series row) and DIR/costs.csv holds what depends on the machine.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/command.hpp"
#include "app/common.hpp"
#include "compare/series.hpp"
#include "scene/output_contract.hpp"

namespace mpsv::app {
namespace {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

constexpr const char* kPlanFile = "sweep.json";
constexpr const char* kJobsFile = "jobs.txt";
constexpr const char* kSlurmFile = "slurm_array.sh";
constexpr const char* kResultsFile = "results.csv";
constexpr const char* kCostsFile = "costs.csv";
// What a row says of a run whose directory does not exist (its job has not run), and of one without a readable
// run.json or series; otherwise the row holds the run.json status word of the output contract.
constexpr const char* kMissing = "missing";
constexpr const char* kUnreadable = "failed";

struct SweepOptions {
  SceneOptions scene;
  std::vector<std::string> vary;
  std::string out, code = "mps", collect;
  int jobs = 1, threads = 1;
  bool plan_only = false, force = false;
};

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

struct Job {
  std::string name;
  std::vector<std::string> values;  // one per axis, in the axes' order
  std::string command;              // its line of jobs.txt
};

struct Plan {
  fs::path dir;  // the sweep directory, absolute
  std::string scene, code;
  std::vector<std::string> sets;
  std::vector<Axis> axes;
  std::vector<Job> jobs;
  int threads = 1;
};

Axis parseAxis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw SceneError(fmt::format("--vary {}: expected key=v1,v2,...", text));
  Axis a{text.substr(0, eq), {}};
  std::stringstream ss(text.substr(eq + 1));
  for (std::string v; std::getline(ss, v, ',');)
    if (!v.empty()) a.values.push_back(v);
  if (a.values.empty()) throw SceneError(fmt::format("--vary {}: no values", text));
  return a;
}

// A run's name from its values ("l0=0.01_height=0.1"): the last part of each key, quotes dropped, and any
// character a file name or a shell word would trip on replaced by '_'.
std::string runName(const std::vector<Axis>& axes, const std::vector<std::string>& values) {
  std::string name;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const std::string& k = axes[a].key;
    name += (name.empty() ? "" : "_") + k.substr(k.rfind('.') + 1) + "=";
    for (char c : values[a]) {
      if (c == '"' || c == '\'') continue;
      const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
      name += plain ? c : '_';
    }
  }
  return name.empty() ? "base" : name;
}

fs::path runDir(const Plan& p, const Job& j) { return p.dir / "runs" / j.name; }
fs::path logFile(const Plan& p, const Job& j) { return p.dir / "logs" / (j.name + ".log"); }

// Every combination, each checked to be a valid scene before anything is written or runs.
Plan makePlan(const SweepOptions& o) {
  if (o.code != "mps" && o.code != "foam") throw SceneError(fmt::format("--code {}: expected mps or foam", o.code));
  if (o.threads < 0) throw SceneError(fmt::format("--threads {}: expected 0 (OpenMP's default) or more", o.threads));
  Plan p;
  p.dir = fs::weakly_canonical(fs::absolute(o.out));
  p.scene = fs::weakly_canonical(fs::absolute(o.scene.scene)).string();
  p.code = o.code;
  p.sets = o.scene.sets;
  p.threads = o.threads;
  for (const auto& v : o.vary) p.axes.push_back(parseAxis(v));
  std::vector<std::vector<std::string>> combos(1);
  for (const Axis& a : p.axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& c : combos)
      for (const auto& v : a.values) {
        next.push_back(c);
        next.back().push_back(v);
      }
    combos = std::move(next);
  }
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::string threads = o.threads > 0 ? fmt::format("OMP_NUM_THREADS={} ", o.threads) : "";
  for (const auto& values : combos) {
    Job j{runName(p.axes, values), values, ""};
    for (const Job& other : p.jobs)
      if (other.name == j.name)
        throw SceneError(
            fmt::format("--vary: two runs would share the directory runs/{}; give distinct values", j.name));
    std::vector<Override> overrides = o.scene.overrides();
    for (std::size_t a = 0; a < p.axes.size(); ++a) overrides.push_back({p.axes[a].key, values[a]});
    loadScene(o.scene.scene, overrides);
    p.jobs.push_back(j);
  }
  const std::string logs = shellQuote((p.dir / "logs").string());
  for (Job& j : p.jobs) {
    std::string sets = o.scene.setsForCommandLine();
    for (std::size_t a = 0; a < p.axes.size(); ++a) sets += " --set " + shellQuote(p.axes[a].key + "=" + j.values[a]);
    j.command = fmt::format("mkdir -p {} && {}{} {} {}{} --out {} --force --quiet > {} 2>&1", logs, threads,
                            shellQuote(self), p.code, shellQuote(p.scene), sets, shellQuote(runDir(p, j).string()),
                            shellQuote(logFile(p, j).string()));
  }
  return p;
}

// What the runs depend on; two plans with the same definition make the same runs.
ojson definition(const ojson& plan) {
  ojson d;
  for (const char* k : {"scene", "code", "sets", "axes"}) d[k] = plan.contains(k) ? plan[k] : ojson();
  return d;
}

ojson planJson(const Plan& p) {
  ojson axes = ojson::array(), jobs = ojson::array();
  for (const Axis& a : p.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  for (std::size_t k = 0; k < p.jobs.size(); ++k) {
    const Job& j = p.jobs[k];
    ojson values = ojson::object();
    for (std::size_t a = 0; a < p.axes.size(); ++a) values[p.axes[a].key] = j.values[a];
    jobs.push_back({{"name", j.name},
                    {"line", k + 1},
                    {"values", values},
                    {"dir", (fs::path("runs") / j.name).string()},
                    {"log", (fs::path("logs") / (j.name + ".log")).string()}});
  }
  return {{"scene", p.scene}, {"code", p.code},       {"sets", p.sets},
          {"axes", axes},     {"threads", p.threads}, {"jobs", jobs}};
}

ojson readPlanFile(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", file.string()));
  try {
    return ojson::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: not a sweep plan (expected JSON: {})", file.string(), e.what()));
  }
}

// Claims DIR for the plan: a new or empty directory, one holding the same plan (its finished runs are kept), or
// an earlier sweep's runs/ without a plan. Another plan, or a directory that is not a sweep's, needs --force, which
// removes its contents as the other commands' --force does.
void claimSweepDirectory(const Plan& p, bool force) {
  const fs::path file = p.dir / kPlanFile;
  if (force) {
    claimOutputDirectory(p.dir, true);
  } else if (fs::exists(file)) {
    if (definition(readPlanFile(file)) != definition(planJson(p)))
      throw std::runtime_error(fmt::format(
          "{}: holds another sweep (its scene, --set, --vary or --code differ); pass --force to replace it and "
          "remove its runs, or choose another --out",
          file.string()));
  } else if (fs::exists(p.dir) && !fs::is_directory(p.dir)) {
    throw std::runtime_error(fmt::format("--out {}: exists and is not a directory", p.dir.string()));
  } else if (fs::exists(p.dir) && !fs::is_empty(p.dir) && !fs::is_directory(p.dir / "runs")) {
    throw std::runtime_error(
        fmt::format("--out {}: not empty and not a sweep directory (no {}, no runs/); pass --force to overwrite it",
                    p.dir.string(), kPlanFile));
  }
  fs::create_directories(p.dir / "runs");
  fs::create_directories(p.dir / "logs");
}

void writePlan(const Plan& p) {
  std::ofstream(p.dir / kPlanFile) << planJson(p).dump(2) << "\n";
  std::ofstream list(p.dir / kJobsFile);
  for (const Job& j : p.jobs) list << j.command << "\n";
  list.close();
  // #SBATCH lines come before any command: sbatch reads none after the first.
  const fs::path script = p.dir / kSlurmFile;
  std::ofstream slurm(script);
  slurm << "#!/bin/bash\n"
        << "#SBATCH --job-name=mpsv-sweep\n"
        << "#SBATCH --array=1-" << p.jobs.size() << "\n"
        << "#SBATCH --cpus-per-task=" << std::max(1, p.threads) << "\n"
        << "#SBATCH --output=" << (p.dir / "logs" / "slurm_%A_%a.out").string() << "\n"
        << "# Task i runs line i of jobs.txt (its run in runs/, its log in logs/). Submit with\n"
        << "#   sbatch --array=1-" << p.jobs.size() << " " << shellQuote(script.string()) << "\n"
        << "# and collect with: mpsverify sweep --collect " << shellQuote(p.dir.string()) << "\n"
        << "set -euo pipefail\n"
        << "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << shellQuote((p.dir / kJobsFile).string()) << ")\n"
        << "[ -n \"$line\" ] || { echo \"slurm_array.sh: jobs.txt has no line ${SLURM_ARRAY_TASK_ID}\" >&2; exit 2; }\n"
        << "exec /bin/sh -c \"$line\"\n";
  slurm.close();
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

// A finished run (the contract's one status word), which the built-in runner does not run again.
bool completed(const fs::path& dir) {
  std::ifstream in(dir / contract::kRunFile);
  if (!in) return false;
  try {
    return contract::isCompleted(nlohmann::json::parse(in).value(contract::field::kStatus, ""));
  } catch (const std::exception&) {
    return false;
  }
}

const ojson& field(const ojson& j, const char* key, const fs::path& file, const char* expected) {
  if (!j.is_object() || !j.contains(key))
    throw std::runtime_error(fmt::format("{}: no \"{}\" (expected {})", file.string(), key, expected));
  return j[key];
}

std::string csvCell(const ojson& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// Builds DIR/results.csv and DIR/costs.csv from DIR/sweep.json and the run directories, whichever engine made
// them. Returns the number of runs that did not complete, missing ones included.
int collect(const fs::path& dir) {
  const fs::path file = dir / kPlanFile;
  if (!fs::exists(file))
    throw std::runtime_error(fmt::format(
        "{}: not found; --collect expects a sweep directory, written by `mpsverify sweep SCENE --vary ... --out "
        "DIR` (with --plan, or by its own run)",
        file.string()));
  const ojson plan = readPlanFile(file);
  const ojson& axes = field(plan, "axes", file, "the array of {key, values}");
  const ojson& jobs = field(plan, "jobs", file, "the array of {name, values, dir}");
  if (!axes.is_array() || !jobs.is_array())
    throw std::runtime_error(fmt::format("{}: \"axes\" and \"jobs\" must be arrays", file.string()));
  std::vector<std::string> keys;
  for (const ojson& a : axes) keys.push_back(field(a, "key", file, "a scene key in every axis").get<std::string>());

  std::ofstream table(dir / kResultsFile), costs(dir / kCostsFile);
  for (const auto& k : keys) {
    table << k << ",";
    costs << k << ",";
  }
  table << "status,elements,steps,t,front_x,overflow_volume,overflow_sand_volume,fluid_volume,"
           "initial_fluid_volume,lost\n";
  costs << "status,wall_seconds,threads,processes\n";
  int failed = 0, missing = 0;
  for (const ojson& j : jobs) {
    const ojson& values = field(j, "values", file, "the run's value of every axis");
    for (const auto& k : keys) {
      const std::string v = csvCell(field(values, k.c_str(), file, "the run's value of every axis"));
      table << v << ",";
      costs << v << ",";
    }
    const fs::path run = dir / field(j, "dir", file, "the run directory, relative to the sweep's").get<std::string>();
    std::string status = kMissing;
    ojson record;
    compare::Table series;
    if (!fs::is_directory(run)) {
      ++missing;
      fmt::print(stderr, "sweep: {}: run directory missing; expected the output of line {} of {}\n", run.string(),
                 j.value("line", 0), (dir / kJobsFile).string());
    } else {
      try {
        std::ifstream in(run / contract::kRunFile);
        if (!in) throw std::runtime_error(fmt::format("{}: not found", (run / contract::kRunFile).string()));
        record = ojson::parse(in);
        status = record.value(contract::field::kStatus, std::string(kUnreadable));
        if (contract::isCompleted(status)) series = compare::readCsv(run / contract::kSeriesFile);
      } catch (const std::exception& e) {
        fmt::print(stderr, "sweep: {}: {}\n", run.string(), e.what());
        status = kUnreadable;
      }
    }
    const auto number = [&](const char* k) {
      return record.contains(k) && record[k].is_number() ? record[k].dump() : std::string();
    };
    costs << status << "," << number(contract::field::kWallSeconds) << "," << number("threads") << ","
          << number("processes") << "\n";
    if (!contract::isCompleted(status) || !series.has("fluid_volume") || series.rows() == 0) {
      ++failed;
      table << (contract::isCompleted(status) ? kUnreadable : status) << ",,,,,,,,,\n";
      continue;
    }
    const auto last = [&](const char* c) { return series.has(c) ? series.at(c).back() : NAN; };
    const auto& volume = series.at("fluid_volume");
    table << fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", status,
                         record.value(contract::field::kElements, 0L), record.value(contract::field::kSteps, 0L),
                         last("t"), last("front_x"), last("overflow_volume"), last("overflow_sand_volume"),
                         volume.back(), volume.front(), series.has("lost") ? last("lost") : 0.0);
  }
  fmt::print("sweep: {} runs, {} completed, {} failed, {} missing; table {}, costs {}\n", jobs.size(),
             jobs.size() - failed, failed - missing, missing, (dir / kResultsFile).string(),
             (dir / kCostsFile).string());
  return failed;
}

// The built-in runner: the lines of jobs.txt, --jobs at a time, except runs that already completed.
void runJobs(const Plan& p, int parallel) {
  std::atomic<std::size_t> next{0};
  std::mutex print;
  auto worker = [&] {
    for (std::size_t k; (k = next++) < p.jobs.size();) {
      const Job& j = p.jobs[k];
      if (completed(runDir(p, j))) {
        std::lock_guard lock(print);
        fmt::print("sweep: {} already completed\n", j.name);
        continue;
      }
      {
        std::lock_guard lock(print);
        fmt::print("sweep: running {} ({}/{})\n", j.name, k + 1, p.jobs.size());
      }
      const int status = runShell(j.command);
      std::lock_guard lock(print);
      if (status == 0)
        fmt::print("sweep: {} done\n", j.name);
      else
        fmt::print("sweep: {} FAILED (status {}); log {}\n", j.name, status, logFile(p, j).string());
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, parallel); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

int runSweep(const SweepOptions& o) {
  if (!o.collect.empty()) return collect(fs::absolute(o.collect)) ? 1 : 0;
  if (o.scene.scene.empty()) throw SceneError("sweep: expected a scene file (or --collect DIR)");
  if (o.vary.empty()) throw SceneError("sweep: expected at least one --vary key=v1,v2,...");
  if (o.out.empty()) throw SceneError("sweep: expected --out DIR");
  const Plan p = makePlan(o);
  claimSweepDirectory(p, o.force);
  writePlan(p);
  if (o.plan_only) {
    const auto q = [&](const char* f) { return shellQuote((p.dir / f).string()); };
    fmt::print(
        "sweep: plan of {} runs in {} ({}, {}, {})\n"
        "  GNU parallel: parallel --joblog {} --resume < {}\n"
        "  Slurm:        sbatch --array=1-{} {}\n"
        "  then:         mpsverify sweep --collect {}\n",
        p.jobs.size(), p.dir.string(), kPlanFile, kJobsFile, kSlurmFile, q("joblog"), q(kJobsFile), p.jobs.size(),
        q(kSlurmFile), shellQuote(p.dir.string()));
    return 0;
  }
  runJobs(p, o.jobs);
  return collect(p.dir) ? 1 : 0;
}

const RegisterCommand registration{
    "sweep", "run the cross product of scene values (resumable; built-in, GNU parallel or Slurm) and tabulate it",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<SweepOptions>();
      // Not SceneOptions::add: the scene is not required with --collect.
      auto* scene = sub.add_option("scene", o->scene.scene, "scene file (TOML)")->check(CLI::ExistingFile);
      auto* sets =
          sub.add_option("--set", o->scene.sets, "override a scene value for every run, e.g. --set mps.l0=0.005")
              ->take_all();
      auto* vary = sub.add_option("--vary", o->vary, "key=v1,v2,... (repeatable)");
      auto* out = sub.add_option("--out", o->out,
                                 "sweep directory (sweep.json, jobs.txt, slurm_array.sh, runs/, logs/, "
                                 "results.csv, costs.csv)");
      auto* jobs = sub.add_option("--jobs", o->jobs, "runs at a time of the built-in runner")->capture_default_str();
      auto* threads = sub.add_option("--threads", o->threads,
                                     "OpenMP threads of each run, written into every job line and the Slurm script "
                                     "(0: OpenMP's default, every core)")
                          ->capture_default_str();
      auto* code = sub.add_option("--code", o->code, "mps or foam")->capture_default_str();
      auto* plan =
          sub.add_flag("--plan", o->plan_only, "write the plan (sweep.json, jobs.txt, slurm_array.sh) and run nothing");
      auto* force =
          sub.add_flag("--force", o->force, "remove what --out holds first (another sweep's plan there needs it)");
      sub.add_option("--collect", o->collect,
                     "build DIR/results.csv and DIR/costs.csv from the runs of the plan DIR/sweep.json")
          ->excludes(scene)
          ->excludes(sets)
          ->excludes(vary)
          ->excludes(out)
          ->excludes(jobs)
          ->excludes(threads)
          ->excludes(code)
          ->excludes(plan)
          ->excludes(force);
      return [o] { return runSweep(*o); };
    }};

}  // namespace
}  // namespace mpsv::app
