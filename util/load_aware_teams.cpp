#include "util/load_aware_teams.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace mpsv {

std::optional<double> machineBusyTicks(std::string_view proc_stat) {
  std::istringstream in{std::string(proc_stat.substr(0, proc_stat.find('\n')))};
  std::string label;
  in >> label;
  if (label != "cpu") return std::nullopt;
  // user nice system idle iowait irq softirq steal: idle and iowait are the CPUs' free time.
  double field[8];
  for (double& f : field)
    if (!(in >> f)) return std::nullopt;
  return field[0] + field[1] + field[2] + field[5] + field[6] + field[7];
}

double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::optional<CpuSample> sampleCpu() {
  std::ifstream file("/proc/stat");
  std::string first;
  if (!std::getline(file, first)) return std::nullopt;
  const std::optional<double> ticks = machineBusyTicks(first);
  const long ticks_per_second = sysconf(_SC_CLK_TCK);
  const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  if (!ticks || ticks_per_second <= 0 || cpus <= 0) return std::nullopt;
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return std::nullopt;
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  CpuSample s;
  s.wall = monotonicSeconds();
  s.machine_busy = *ticks / static_cast<double>(ticks_per_second);
  s.own = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  s.cpus = static_cast<int>(cpus);
  return s;
}

int teamSizeFor(int max_threads, int cpus, double others_busy) {
  const int free_cores = static_cast<int>(std::floor(static_cast<double>(cpus) - std::max(others_busy, 0.0) + 0.25));
  return std::clamp(free_cores, 1, std::max(max_threads, 1));
}

LoadAwareTeams::LoadAwareTeams(int max_threads, Sampler sampler, double interval_seconds, double first_interval_seconds,
                               Clock clock)
    : max_threads_(std::max(max_threads, 1)),
      sampler_(std::move(sampler)),
      clock_(std::move(clock)),
      interval_(interval_seconds),
      next_interval_(first_interval_seconds),
      last_(sampler_()),
      threads_(max_threads_) {}

int LoadAwareTeams::update() {
  if (!last_ || max_threads_ == 1 || clock_() - last_->wall < next_interval_) return threads_;
  const std::optional<CpuSample> now = sampler_();
  if (!now) return threads_;
  const double wall = now->wall - last_->wall;
  if (wall < next_interval_) return threads_;
  // The ticks of /proc/stat are coarse (10 ms): over the first tenth of a second the estimate is good to about a
  // fifth of a core, over a second to a few per cent.
  const double others = ((now->machine_busy - last_->machine_busy) - (now->own - last_->own)) / wall;
  threads_ = teamSizeFor(max_threads_, now->cpus, others);
  last_ = now;
  next_interval_ = interval_;
  return threads_;
}

}  // namespace mpsv
