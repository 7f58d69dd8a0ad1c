// A sweep's plan run by three engines on this machine: the built-in runner, GNU parallel from jobs.txt and Slurm
// from slurm_array.sh, on a single-node cluster the fixture starts (munged, slurmctld, slurmd) and stops after the
// test, passed or failed. A coarse four-run dam break sweep (L/10, 0.1 s); `sweep --collect` of each engine's runs
// must give the built-in runner's results.csv byte for byte, since MPS runs are deterministic.
#include <fcntl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {
namespace fs = std::filesystem;

const fs::path kRoot = fs::path(MPSV_TEST_OUTPUT) / "cluster";
constexpr int kRuns = 4;

// The sweep every engine runs: two column heights by two free-surface thresholds.
std::string sweepCommand(const fs::path& out, const std::string& extra = "",
                         const std::string& heights = "0.292,0.219") {
  return fmt::format(
      "'{}' sweep '{}' --set mps.l0=0.0146 --set time.end=0.1 --vary column.height={} "
      "--vary mps.surface_pnd.beta=0.97,0.95 --out '{}'{}",
      MPSV_BINARY, (fs::path(MPSV_SOURCE_DIR) / "scenes" / "dam_break.toml").string(), heights, out.string(), extra);
}

// The built-in runner gives each run two threads, the other engines' job lines one: the table must not change.
constexpr const char* kBuiltInOptions = " --jobs 1 --threads 2";

int sh(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

// Runs `command` with its output in `log`; the exit status.
int sh(const std::string& command, const fs::path& log) {
  return sh(fmt::format("{} > '{}' 2>&1", command, log.string()));
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

bool onPath(const std::string& program) { return sh(fmt::format("command -v '{}' > /dev/null 2>&1", program)) == 0; }

std::map<fs::path, fs::file_time_type> runRecordTimes(const fs::path& sweep) {
  std::map<fs::path, fs::file_time_type> times;
  for (const auto& run : fs::directory_iterator(sweep / "runs"))
    if (fs::exists(run.path() / "run.json")) times[run.path()] = fs::last_write_time(run.path() / "run.json");
  return times;
}

// The built-in runner's results.csv, the reference of the other engines. CTest may run this executable's tests at
// the same time, so it is made under a lock; runs older than the binary are made again.
std::string builtInResults(bool fresh) {
  fs::create_directories(kRoot);
  const int lock = ::open((kRoot / "builtin.lock").c_str(), O_CREAT | O_RDWR, 0644);
  ::flock(lock, LOCK_EX);
  const fs::path out = kRoot / "builtin";
  const auto runs = fs::exists(out / "runs") ? runRecordTimes(out) : decltype(runRecordTimes(out)){};
  bool current = runs.size() == kRuns;
  for (const auto& [dir, time] : runs) current = current && time > fs::last_write_time(MPSV_BINARY);
  if (fresh || !current) fs::remove_all(out);
  const int rc = sh(sweepCommand(out, kBuiltInOptions), kRoot / "builtin.log");
  ::flock(lock, LOCK_UN);
  ::close(lock);
  EXPECT_EQ(rc, 0) << slurp(kRoot / "builtin.log");
  return slurp(out / "results.csv");
}

// (a) The built-in runner: four completed runs, nothing machine-dependent in results.csv, the costs beside it; a
// second run of the same command runs nothing and gives the same table.
TEST(SweepEngines, BuiltInRunner) {
  const std::string results = builtInResults(true);
  const fs::path out = kRoot / "builtin";
  const auto rows = lines(results);
  ASSERT_EQ(rows.size(), 1u + kRuns) << results;
  EXPECT_EQ(rows[0].rfind("column.height,mps.surface_pnd.beta,status,elements,steps,t,front_x,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[0].find("wall_seconds"), std::string::npos) << rows[0];
  for (int k = 1; k <= kRuns; ++k) EXPECT_NE(rows[k].find(",completed,"), std::string::npos) << rows[k];
  EXPECT_EQ(rows[1].rfind("0.292,0.97,completed,", 0), 0u) << rows[1];

  const auto costs = lines(slurp(out / "costs.csv"));
  ASSERT_EQ(costs.size(), 1u + kRuns);
  EXPECT_EQ(costs[0], "column.height,mps.surface_pnd.beta,status,wall_seconds,threads,processes");
  EXPECT_EQ(costs[1].rfind("0.292,0.97,completed,", 0), 0u) << costs[1];
  EXPECT_EQ(costs[1].substr(costs[1].size() - 3), ",2,") << costs[1];  // two OpenMP threads, no MPI processes

  // The plan: one line per run; the Slurm script's #SBATCH lines before its first command.
  EXPECT_EQ(lines(slurp(out / "jobs.txt")).size(), std::size_t{kRuns});
  bool command_seen = false;
  for (const auto& l : lines(slurp(out / "slurm_array.sh"))) {
    if (l.rfind("#SBATCH", 0) == 0) {
      EXPECT_FALSE(command_seen) << "#SBATCH after a command: " << l;
    }
    if (!l.empty() && l[0] != '#') command_seen = true;
  }
  EXPECT_TRUE(fs::is_regular_file(out / "sweep.json"));

  ASSERT_EQ(sh(sweepCommand(out, kBuiltInOptions), kRoot / "builtin_again.log"), 0);
  const std::string again = slurp(kRoot / "builtin_again.log");
  std::size_t skipped = 0;
  for (std::size_t at = 0; (at = again.find("already completed", at)) != std::string::npos; ++at) ++skipped;
  EXPECT_EQ(skipped, std::size_t{kRuns}) << again;
  EXPECT_EQ(slurp(out / "results.csv"), results);
}

// (b) GNU parallel runs jobs.txt as it is; run again with --resume it runs nothing.
TEST(SweepEngines, GnuParallel) {
  if (!onPath("parallel")) GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel)";
  const fs::path out = kRoot / "parallel";
  fs::remove_all(out);
  ASSERT_EQ(sh(sweepCommand(out, " --plan"), kRoot / "parallel_plan.log"), 0) << slurp(kRoot / "parallel_plan.log");
  EXPECT_TRUE(fs::is_empty(out / "runs")) << "--plan ran something";
  const std::string parallel =
      fmt::format("timeout 300 parallel --joblog '{0}/joblog' --resume < '{0}/jobs.txt'", out.string());
  ASSERT_EQ(sh(parallel, kRoot / "parallel.log"), 0) << slurp(kRoot / "parallel.log");
  const auto joblog = lines(slurp(out / "joblog"));
  ASSERT_EQ(joblog.size(), 1u + kRuns) << slurp(out / "joblog");
  const auto before = runRecordTimes(out);
  EXPECT_EQ(before.size(), std::size_t{kRuns});

  ASSERT_EQ(sh(parallel, kRoot / "parallel_resume.log"), 0) << slurp(kRoot / "parallel_resume.log");
  EXPECT_EQ(lines(slurp(out / "joblog")), joblog) << "--resume ran a job again";
  EXPECT_EQ(runRecordTimes(out), before) << "--resume rewrote a run";

  ASSERT_EQ(sh(fmt::format("'{}' sweep --collect '{}'", MPSV_BINARY, out.string()), kRoot / "parallel_collect.log"), 0)
      << slurp(kRoot / "parallel_collect.log");
  EXPECT_EQ(slurp(out / "results.csv"), builtInResults(false));
}

// A single-node Slurm cluster in a folder: munged with its own key and socket, slurmctld and slurmd in the
// foreground as children of the test, on ports of their own. The destructor stops them whatever the test did.
class SlurmCluster {
 public:
  explicit SlurmCluster(fs::path dir) : dir_(std::move(dir)) {}
  SlurmCluster(const SlurmCluster&) = delete;
  SlurmCluster& operator=(const SlurmCluster&) = delete;
  ~SlurmCluster() {
    for (auto it = daemons_.rbegin(); it != daemons_.rend(); ++it) stop(it->pid);
  }

  fs::path conf() const { return dir_ / "slurm.conf"; }

  // Empty when the node is idle, otherwise why not, with the daemons' error lines.
  std::string start() {
    for (const char* p : {"munged", "slurmctld", "slurmd", "sbatch", "sinfo"})
      if (!onPath(p)) return fmt::format("{} is not installed (Debian packages slurm-wlm and munge)", p);
    if (::geteuid() != 0) return "slurmd runs jobs as their user and needs root";
    stopLeftovers();
    fs::remove_all(dir_);
    for (const char* d : {"munge", "state", "spool", "log"}) fs::create_directories(dir_ / d);
    fs::permissions(dir_ / "munge", fs::perms::owner_all);
    const fs::path key = dir_ / "munge" / "munge.key", socket = dir_ / "munge" / "munge.socket";
    const std::string make_key =
        onPath("mungekey") ? fmt::format("mungekey --create --keyfile='{}'", key.string())
                           : fmt::format("head -c 1024 /dev/urandom > '{0}' && chmod 600 '{0}'", key.string());
    if (sh(make_key, dir_ / "log" / "mungekey.log") != 0) return "munge key: " + slurp(dir_ / "log" / "mungekey.log");
    spawn("munged", {"munged", "--foreground", "--force", "--key-file=" + key.string(), "--socket=" + socket.string(),
                     "--pid-file=" + (dir_ / "munge" / "munged.pid").string(),
                     "--log-file=" + (dir_ / "log" / "munged.log").string(),
                     "--seed-file=" + (dir_ / "munge" / "munged.seed").string()});
    for (int i = 0; i < 50 && !fs::exists(socket); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!fs::exists(socket)) return "munged did not start: " + errors();

    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    std::string node = host;
    node = node.substr(0, node.find('.'));
    const int port = 20000 + 2 * (::getpid() % 10000);  // two ports of this process's own
    const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
    std::ofstream(conf()) << fmt::format(
        "ClusterName=mpsvtest\nSlurmctldHost={node}\nSlurmctldPort={port}\nSlurmdPort={port1}\n"
        "SlurmUser=root\nSlurmdUser=root\nAuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket={socket}\n"
        "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSelectType=select/cons_tres\n"
        "SelectTypeParameters=CR_CPU\nSchedulerType=sched/builtin\nMpiDefault=none\nReturnToService=2\n"
        "AccountingStorageType=accounting_storage/none\nJobCompType=jobcomp/none\n"
        "JobAcctGatherType=jobacct_gather/none\nMailProg=/bin/true\n"
        "StateSaveLocation={dir}/state\nSlurmdSpoolDir={dir}/spool\n"
        "SlurmctldPidFile={dir}/state/slurmctld.pid\nSlurmdPidFile={dir}/spool/slurmd.pid\n"
        "SlurmctldLogFile={dir}/log/slurmctld.log\nSlurmdLogFile={dir}/log/slurmd.log\n"
        "NodeName={node} NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN\n"
        "PartitionName=main Nodes={node} Default=YES MaxTime=INFINITE State=UP\n",
        fmt::arg("node", node), fmt::arg("port", port), fmt::arg("port1", port + 1),
        fmt::arg("socket", socket.string()), fmt::arg("dir", dir_.string()), fmt::arg("cpus", cpus));
    spawn("slurmctld", {"slurmctld", "-D", "-f", conf().string()});
    spawn("slurmd", {"slurmd", "-D", "-f", conf().string()});

    std::string state;
    for (int i = 0; i < 60; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      for (const Daemon& d : daemons_)
        if (::waitpid(d.pid, nullptr, WNOHANG) == d.pid) {
          stopped_.push_back(d.pid);
          return fmt::format("{} exited: {}", d.name, errors());
        }
      sh(fmt::format("SLURM_CONF='{}' sinfo -h -N -o %T", conf().string()), dir_ / "log" / "sinfo.out");
      state = slurp(dir_ / "log" / "sinfo.out");
      if (state.rfind("idle", 0) == 0) return "";
    }
    return fmt::format("node {} not idle after 30 s (sinfo: {}): {}", node, state, errors());
  }

 private:
  struct Daemon {
    std::string name;
    pid_t pid;
  };

  void spawn(const std::string& name, const std::vector<std::string>& args) {
    const std::string out = (dir_ / "log" / (name + ".out")).string();
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::execvp(argv[0], argv.data());
      ::_exit(127);
    }
    if (pid > 0) daemons_.push_back({name, pid});
  }

  void stop(pid_t pid) {
    if (std::find(stopped_.begin(), stopped_.end(), pid) != stopped_.end()) return;
    ::kill(pid, SIGTERM);
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid, nullptr, WNOHANG) == pid) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }

  // Daemons an earlier, crashed run of this test left: each named by its pid file in this folder and still running
  // with a command line that names the folder.
  void stopLeftovers() {
    for (const char* f : {"state/slurmctld.pid", "spool/slurmd.pid", "munge/munged.pid"}) {
      std::ifstream in(dir_ / f);
      pid_t pid = 0;
      if (!(in >> pid) || pid <= 0) continue;
      std::string cmdline = slurp(fs::path("/proc") / std::to_string(pid) / "cmdline");
      std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
      if (cmdline.find(dir_.string()) == std::string::npos) continue;
      ::kill(pid, SIGTERM);
      for (int i = 0; i < 50 && fs::exists(fs::path("/proc") / std::to_string(pid)); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }

  // The daemons' fatal and error lines, as they wrote them.
  std::string errors() const {
    std::string text;
    for (const auto& entry : fs::directory_iterator(dir_ / "log"))
      for (const auto& l : lines(slurp(entry.path())))
        if (l.find("fatal") != std::string::npos || l.find("error") != std::string::npos ||
            l.find("Error") != std::string::npos)
          text += fmt::format("\n  {}: {}", entry.path().filename().string(), l);
    return text.empty() ? "no error in the daemons' logs" : text;
  }

  fs::path dir_;
  std::vector<Daemon> daemons_;
  std::vector<pid_t> stopped_;
};

// (c) Slurm runs slurm_array.sh as a job array, one task per line of jobs.txt.
TEST(SweepEngines, Slurm) {
  SlurmCluster cluster(kRoot / "slurm_cluster");
  if (const std::string error = cluster.start(); !error.empty()) GTEST_SKIP() << "no single-node Slurm: " << error;
  const fs::path out = kRoot / "slurm";
  fs::remove_all(out);
  ASSERT_EQ(sh(sweepCommand(out, " --plan"), kRoot / "slurm_plan.log"), 0) << slurp(kRoot / "slurm_plan.log");
  ASSERT_EQ(sh(fmt::format("SLURM_CONF='{}' timeout 300 sbatch --wait --array=1-{} '{}/slurm_array.sh'",
                           cluster.conf().string(), kRuns, out.string()),
               kRoot / "sbatch.log"),
            0)
      << slurp(kRoot / "sbatch.log");
  EXPECT_EQ(runRecordTimes(out).size(), std::size_t{kRuns});
  ASSERT_EQ(sh(fmt::format("'{}' sweep --collect '{}'", MPSV_BINARY, out.string()), kRoot / "slurm_collect.log"), 0)
      << slurp(kRoot / "slurm_collect.log");
  EXPECT_EQ(slurp(out / "results.csv"), builtInResults(false));
}

// Bad input stops with the file or option and what was expected; nothing here runs a simulation.
TEST(SweepPlan, BadInputIsNamed) {
  const fs::path out = kRoot / "bad_input";
  fs::remove_all(out);
  fs::create_directories(out);
  const fs::path log = kRoot / "bad_input.log";

  EXPECT_NE(sh(fmt::format("'{}' sweep --collect '{}'", MPSV_BINARY, out.string()), log), 0);
  EXPECT_NE(slurp(log).find((out / "sweep.json").string() + ": not found"), std::string::npos) << slurp(log);

  // A plan whose runs have not run: the table says so, and the missing directories are named.
  ASSERT_EQ(sh(sweepCommand(out / "plan", " --plan"), log), 0) << slurp(log);
  EXPECT_EQ(sh(fmt::format("'{}' sweep --collect '{}'", MPSV_BINARY, (out / "plan").string()), log), 1);
  EXPECT_NE(slurp(log).find("run directory missing; expected the output of line 1 of"), std::string::npos)
      << slurp(log);
  const auto rows = lines(slurp(out / "plan" / "results.csv"));
  ASSERT_EQ(rows.size(), 1u + kRuns);
  EXPECT_EQ(rows[1], "0.292,0.97,missing,,,,,,,,,");

  // The same plan again is not an overwrite; another plan is, and needs --force.
  EXPECT_EQ(sh(sweepCommand(out / "plan", " --plan"), log), 0) << slurp(log);
  const std::string other = sweepCommand(out / "plan", " --plan", "0.292,0.2");
  EXPECT_NE(sh(other, log), 0);
  EXPECT_NE(slurp(log).find("sweep.json: holds another sweep"), std::string::npos) << slurp(log);
  EXPECT_NE(slurp(log).find("--force"), std::string::npos) << slurp(log);
  EXPECT_EQ(sh(other + " --force", log), 0) << slurp(log);
  EXPECT_NE(slurp(out / "plan" / "sweep.json").find("\"0.2\""), std::string::npos);

  // A directory that is not a sweep's.
  fs::create_directories(out / "other");
  std::ofstream(out / "other" / "x.txt") << "x\n";
  EXPECT_NE(sh(sweepCommand(out / "other", " --plan"), log), 0);
  EXPECT_NE(slurp(log).find("not empty and not a sweep directory"), std::string::npos) << slurp(log);

  // --collect with the options of a plan.
  EXPECT_NE(sh(fmt::format("'{}' sweep --collect '{}' --vary mps.l0=0.01", MPSV_BINARY, out.string()), log), 0);
  EXPECT_NE(slurp(log).find("--vary excludes --collect"), std::string::npos) << slurp(log);
}

}  // namespace
