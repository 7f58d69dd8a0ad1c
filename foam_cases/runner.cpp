// Runs the OpenFOAM stages of a generated case (see runner.hpp).
#include "foam_cases/runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "util/progress.hpp"

namespace mpsv::foam {
namespace fs = std::filesystem;
namespace {

constexpr const char* kDefaultFoamDir = "/usr/share/openfoam";

// The running child's process group. It is not the terminal's foreground group, so Ctrl-C and SIGTERM reach
// only mpsverify; the handler passes them on, so that no solver is left running.
volatile sig_atomic_t g_child = 0;
volatile sig_atomic_t g_interrupted = 0;

void forwardSignal(int sig) {
  g_interrupted = sig;
  if (g_child > 0) kill(-static_cast<pid_t>(g_child), sig);
}

// Installs the forwarding handler for SIGINT and SIGTERM while alive.
class SignalForward {
 public:
  SignalForward() {
    struct sigaction sa {};
    sa.sa_handler = forwardSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalForward() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::string onPath(const std::string& exe) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::stringstream ss(path);
  for (std::string dir; std::getline(ss, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / exe;
    if (access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p.string();
  }
  return {};
}

std::string describeStatus(int status) {
  if (WIFEXITED(status)) return fmt::format("exit status {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return "unknown status";
}

// A child process in its own process group, stdout and stderr into `log`, working directory `dir`.
pid_t spawn(const std::vector<std::string>& argv, const fs::path& dir, const fs::path& log) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string where = fs::absolute(dir).string();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(fmt::format("cannot start {}: {}", argv[0], std::strerror(errno)));
  if (pid == 0) {
    setpgid(0, 0);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || chdir(dir.c_str()) != 0) _exit(126);
    setenv("PWD", where.c_str(), 1);  // OpenFOAM warns when PWD is not the working directory
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
    const int in = open("/dev/null", O_RDONLY);
    if (in >= 0) dup2(in, STDIN_FILENO);
    execvp(args[0], args.data());
    std::fprintf(stderr, "cannot execute %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  setpgid(pid, pid);  // also from the parent, so that the group exists before we might signal it
  g_child = pid;
  if (g_interrupted) kill(-pid, g_interrupted);
  return pid;
}

// Reads what was appended to a log since the last call.
class LogTail {
 public:
  explicit LogTail(fs::path file) : file_(std::move(file)) {}
  std::string next() {
    std::ifstream in(file_, std::ios::binary);
    if (!in) return {};
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::streamoff>(in.tellg());
    if (size <= offset_) return {};
    in.seekg(offset_);
    std::string chunk(static_cast<std::size_t>(size - offset_), '\0');
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    chunk.resize(static_cast<std::size_t>(in.gcount()));
    offset_ += static_cast<std::streamoff>(chunk.size());
    return chunk;
  }

 private:
  fs::path file_;
  std::streamoff offset_ = 0;
};

std::string fatalText(const fs::path& log) {
  std::ifstream in(log);
  SolverLogState st;
  std::stringstream ss;
  ss << in.rdbuf();
  st.parse(ss.str() + "\n");
  return st.fatal;
}

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

struct Stage {
  std::string name;  // what the messages call it, e.g. "blockMesh", "topoSet (solid)"
  std::vector<std::string> argv;
  std::string log;  // file name in the case
};

}  // namespace

void SolverLogState::parse(const std::string& text) {
  pending_ += text;
  std::size_t start = 0;
  while (true) {
    const auto end = pending_.find('\n', start);
    if (end == std::string::npos) break;
    const std::string line = pending_.substr(start, end - start);
    start = end + 1;
    const std::string t = trim(line);
    if (in_fatal_) {
      if (t.empty() && fatal_lines_ > 1) {
        in_fatal_ = false;
      } else if (!t.empty()) {
        fatal += (fatal.empty() ? "" : " ") + t;
        ++fatal_lines_;
        if (fatal_lines_ > 8) in_fatal_ = false;
      }
      continue;
    }
    if (startsWith(line, "Time = ")) {
      time = std::strtod(line.c_str() + 7, nullptr);
      ++steps;
    } else if (startsWith(line, "deltaT = ")) {
      delta_t = std::strtod(line.c_str() + 9, nullptr);
      min_delta_t = min_delta_t == 0.0 ? delta_t : std::min(min_delta_t, delta_t);
      max_delta_t = std::max(max_delta_t, delta_t);
    } else if (startsWith(line, "Courant Number mean:")) {
      const auto pos = line.find("max:");
      if (pos != std::string::npos) {
        courant_max = std::strtod(line.c_str() + pos + 4, nullptr);
        courant_max_seen = std::max(courant_max_seen, courant_max);
      }
    } else if (t.find("FOAM FATAL") != std::string::npos && fatal.empty()) {
      in_fatal_ = true;
      fatal_lines_ = 0;
    } else if (t.find("sigFpe::sigHandler") != std::string::npos || t.find("signal 8") != std::string::npos ||
               (t.find("Floating point exception") != std::string::npos && t.find("trapping") == std::string::npos)) {
      fpe = true;  // the stack trace of OpenFOAM's trap, or mpirun's report of a rank killed by SIGFPE
    } else if (startsWith(t, "Build") && version.empty()) {
      const auto colon = t.find(':');
      if (colon != std::string::npos) version = trim(t.substr(colon + 1));
    }
  }
  pending_.erase(0, start);
}

void checkOpenFoam(int processes, const MeshPlan& plan, bool needs_zones, const std::string& solver) {
  const bool needs_subset = plan.needsSubset();
  const char* env = std::getenv("WM_PROJECT_DIR");
  if (env == nullptr || *env == '\0') {
    if (fs::exists(fs::path(kDefaultFoamDir) / "etc" / "controlDict"))
      setenv("WM_PROJECT_DIR", kDefaultFoamDir, 1);
    else
      throw StageError("OpenFOAM", 0.0, {},
                       fmt::format("OpenFOAM not found: WM_PROJECT_DIR is unset and {}/etc/controlDict does not "
                                   "exist (install OpenFOAM, e.g. Debian's package openfoam, or set WM_PROJECT_DIR)",
                                   kDefaultFoamDir));
  } else if (!fs::exists(fs::path(env) / "etc" / "controlDict")) {
    throw StageError("OpenFOAM", 0.0, {},
                     fmt::format("OpenFOAM not found: WM_PROJECT_DIR={} has no etc/controlDict", env));
  }
  std::vector<std::string> exes = {"blockMesh", "setFields", solver};
  if (needs_subset || needs_zones) exes.push_back("topoSet");
  if (needs_subset) exes.insert(exes.end(), {"subsetMesh", "foamDictionary"});
  if (plan.grid.turned()) exes.push_back("transformPoints");
  if (processes > 1) exes.insert(exes.end(), {"decomposePar", "reconstructPar", "mpirun"});
  for (const auto& e : exes)
    if (onPath(e).empty())
      throw StageError("OpenFOAM", 0.0, {},
                       fmt::format("OpenFOAM not found: '{}' is not on PATH (install OpenFOAM, e.g. Debian's package "
                                   "openfoam{})",
                                   e, e == "mpirun" ? ", and an MPI runtime for --np > 1" : ""));
}

namespace {

// The stages before the solver: the mesh, its staircase, the zones of the function objects, the initial water
// and the decomposition.
std::vector<Stage> preStages(const Scene& scene, const MeshPlan& plan, int np) {
  std::vector<Stage> pre = {{"blockMesh", {"blockMesh"}, "log.blockMesh"}};
  if (plan.needsSubset()) {
    pre.push_back({"topoSet (staircase cells)", {"topoSet", "-dict", "system/topoSetDict.solid"}, "log.topoSet.solid"});
    pre.push_back({"subsetMesh", {"subsetMesh", kFluidSet, "-patch", kWallPatch, "-overwrite"}, "log.subsetMesh"});
    // The walls were noSlip through subsetMesh (writeCase): now partialSlip on every wall face, the staircase's
    // included.
    if (scene.wall_slip_length > 0.0)
      pre.push_back({"foamDictionary (wall slip)",
                     {"foamDictionary", "0/U", "-entry", fmt::format("boundaryField/{}", kWallPatch), "-set",
                      wallSlipDictionary(scene, plan.grid)},
                     "log.foamDictionary.slip"});
  }
  // A grid laid out turned (foam.grid_along) is turned back into the scene's frame before anything is placed in it.
  const Grid& g = plan.grid;
  if (g.turned()) {
    pre.push_back({"transformPoints (grid angle)",
                   {"transformPoints", "-rollPitchYaw", fmt::format("(0 0 {:.15g})", g.angleDegrees())},
                   "log.transformPoints.angle"});
    pre.push_back({"transformPoints (grid origin)",
                   {"transformPoints", "-translate", fmt::format("({:.15g} {:.15g} 0)", g.origin.x, g.origin.y)},
                   "log.transformPoints.origin"});
  }
  if (scene.probes.reservoir)
    pre.push_back({"topoSet (reservoir zone)", {"topoSet", "-dict", "system/topoSetDict.zones"}, "log.topoSet.zones"});
  if (!scene.probes.pressure.empty())
    pre.push_back(
        {"topoSet (pressure sensor zones)", {"topoSet", "-dict", "system/topoSetDict.sensors"}, "log.topoSet.sensors"});
  pre.push_back({"setFields", {"setFields"}, "log.setFields"});
  if (np > 1) pre.push_back({"decomposePar", {"decomposePar", "-force"}, "log.decomposePar"});
  return pre;
}

// Runs one utility to its end; throws StageError when it fails or a signal interrupts it.
void runUtility(const fs::path& dir, const Stage& st, double time_reached, RunResult& result) {
  const fs::path log = dir / st.log;
  result.stages.push_back(st.log);
  const pid_t pid = spawn(st.argv, dir, log);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  g_child = 0;
  const std::string fatal = fatalText(log);
  if (g_interrupted)
    throw StageError(st.name, time_reached, log,
                     fmt::format("{} interrupted by signal {} at simulated time {} s; see {}", st.name,
                                 static_cast<int>(g_interrupted), time_reached, log.string()));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fatal.empty())
    throw StageError(st.name, time_reached, log,
                     fmt::format("{} failed ({}) at simulated time {} s; see {}{}{}", st.name, describeStatus(status),
                                 time_reached, log.string(), fatal.empty() ? "" : ": ", fatal));
}

// The solver's command line: serial, or under mpirun on np processes.
std::vector<std::string> solverArgv(const std::string& app, int np) {
  if (np <= 1) return {app};
  std::vector<std::string> argv = {"mpirun"};
  if (geteuid() == 0) argv.push_back("--allow-run-as-root");
  if (static_cast<unsigned>(np) > std::thread::hardware_concurrency()) argv.push_back("--oversubscribe");
  argv.insert(argv.end(), {"-np", std::to_string(np), app, "-parallel"});
  return argv;
}

// When the solver counts as diverged.
struct DivergenceLimits {
  double dt_collapse = 0.0;  // s: a time step below this is a collapse
  double co_blowup = 0.0;    // a Courant number above this is a blow-up
  double max_co = 0.0;       // foam.max_co, for the messages
};

DivergenceLimits divergenceLimits(const Scene& scene, const MeshPlan& plan) {
  const double g_mag = std::hypot(scene.gravity.x, scene.gravity.y);
  const Grid& g = plan.grid;
  DivergenceLimits d;
  // 1e-5 of the time a gravity wave takes to cross a cell.
  d.dt_collapse = 1e-5 * std::min(g.dx, g.dy) / std::sqrt(std::max(g_mag, 1e-12) * (g.y1() - g.y0));
  d.co_blowup = std::max(50.0, 100.0 * scene.foam.max_co);
  d.max_co = scene.foam.max_co;
  return d;
}

// What the solver left: its log as parsed, its exit status and the divergence that stopped it (empty: none).
struct SolverOutcome {
  SolverLogState log;
  int status = 0;
  std::string diverged;
};

// Runs the solver, watching its log for progress and divergence (it is stopped on the first sign).
SolverOutcome watchSolver(const std::vector<std::string>& argv, const fs::path& dir, const fs::path& log,
                          const DivergenceLimits& limits, bool show_progress, mpsv::Progress& progress) {
  const pid_t pid = spawn(argv, dir, log);
  LogTail tail(log);
  SolverOutcome out;
  SolverLogState& st = out.log;
  while (true) {
    const pid_t done = waitpid(pid, &out.status, WNOHANG);
    st.parse(tail.next());
    if (done == pid) break;
    if (out.diverged.empty()) {
      if (st.steps > 0 && st.delta_t > 0 && st.delta_t < limits.dt_collapse)
        out.diverged = fmt::format("time step collapse (deltaT = {:.3g} s < {:.3g} s)", st.delta_t, limits.dt_collapse);
      else if (st.courant_max > limits.co_blowup)
        out.diverged =
            fmt::format("Courant number blow-up (max Co = {:.3g}, limit maxCo = {})", st.courant_max, limits.max_co);
      if (!out.diverged.empty()) kill(-pid, SIGTERM);
    }
    if (show_progress && st.steps > 0)
      progress.update(st.time, st.steps, fmt::format("dt {:.2e} s, Co {:.2f}", st.delta_t, st.courant_max));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  g_child = 0;
  st.parse(tail.next() + "\n");
  return out;
}

// The signs of divergence in the solver's outcome: the one that stopped it, then those in its whole log (a run that
// ends too fast for the watch is judged on these alone).
std::vector<std::string> divergenceSigns(const SolverOutcome& o, const DivergenceLimits& limits) {
  const SolverLogState& st = o.log;
  std::vector<std::string> signs;
  if (!o.diverged.empty()) signs.push_back(o.diverged);
  if (st.fpe || (WIFSIGNALED(o.status) && WTERMSIG(o.status) == SIGFPE)) signs.push_back("floating point exception");
  if (o.diverged.empty() && st.min_delta_t > 0 && st.min_delta_t < limits.dt_collapse)
    signs.push_back(
        fmt::format("time step collapse (deltaT down to {:.3g} s < {:.3g} s)", st.min_delta_t, limits.dt_collapse));
  if (o.diverged.empty() && st.courant_max_seen > limits.co_blowup)
    signs.push_back(
        fmt::format("Courant number blow-up (max Co = {:.3g}, limit maxCo = {})", st.courant_max_seen, limits.max_co));
  return signs;
}

// Why the solver's run does not count as finished; empty when it reached time.end cleanly.
std::string failureReason(const SolverOutcome& o, const DivergenceLimits& limits, double end) {
  const SolverLogState& st = o.log;
  const auto signs = divergenceSigns(o, limits);
  if (g_interrupted) return fmt::format("interrupted by signal {}", static_cast<int>(g_interrupted));
  if (!signs.empty()) {
    std::string why = "diverged: " + signs[0];
    for (std::size_t k = 1; k < signs.size(); ++k) why += (k == 1 ? " after " : ", ") + signs[k];
    return why;
  }
  if (!st.fatal.empty()) return "FOAM FATAL ERROR: " + st.fatal;
  if (!(WIFEXITED(o.status) && WEXITSTATUS(o.status) == 0)) return "failed (" + describeStatus(o.status) + ")";
  if (st.time < end - 1e-6 * std::max(1.0, end)) return fmt::format("stopped before time.end = {} s", end);
  return {};
}

// The solver's counts and extremes, as its log gave them.
void recordSolver(const SolverLogState& st, RunResult& result) {
  result.steps = st.steps;
  result.time_reached = st.time;
  result.min_delta_t = st.min_delta_t;
  result.max_delta_t = st.max_delta_t;
  result.max_courant = st.courant_max_seen;
  result.openfoam_version = st.version;
}

}  // namespace

RunResult runCase(const fs::path& dir, const Scene& scene, const MeshPlan& plan, const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  const int np = std::max(1, options.processes);
  const std::string& app = scene.foam.solver;  // interFoam or interIsoFoam, both read the same case
  checkOpenFoam(np, plan, scene.probes.reservoir.has_value() || !scene.probes.pressure.empty(), app);
  RunResult result;
  const SignalForward forward;
  g_interrupted = 0;
  for (const Stage& st : preStages(scene, plan, np)) runUtility(dir, st, 0.0, result);

  const std::string solver = np > 1 ? fmt::format("{} (mpirun -np {})", app, np) : app;
  const fs::path log = dir / ("log." + app);
  result.stages.push_back("log." + app);
  const double end = scene.time.end;
  const DivergenceLimits limits = divergenceLimits(scene, plan);
  mpsv::Progress progress(solver, end);
  const auto t_solver = std::chrono::steady_clock::now();
  const SolverOutcome outcome = watchSolver(solverArgv(app, np), dir, log, limits, options.show_progress, progress);
  result.solver_wall_seconds = seconds(std::chrono::steady_clock::now() - t_solver);
  const SolverLogState& st = outcome.log;
  if (options.show_progress) progress.finish(st.time, st.steps);
  recordSolver(st, result);

  const std::string why = failureReason(outcome, limits, end);
  if (!why.empty())
    throw StageError(solver, st.time, log,
                     fmt::format("{} {} at simulated time {} s of {} s (step {}); see {}", solver, why, st.time, end,
                                 st.steps, log.string()));
  if (np > 1) runUtility(dir, {"reconstructPar", {"reconstructPar"}, "log.reconstructPar"}, st.time, result);
  result.wall_seconds = seconds(std::chrono::steady_clock::now() - t_start);
  return result;
}

}  // namespace mpsv::foam
