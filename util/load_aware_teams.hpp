// The size of a run's OpenMP teams from what the rest of the machine uses. On a machine another process keeps busy, a
// thread that is descheduled stalls every barrier of a step, so the run should use only the free cores. libgomp's
// dynamic teams (OMP_DYNAMIC=true) size the team as the cores less the load average, which counts the run's own
// threads: on an idle two-core machine a run drops to one thread within its first minute. Here the load of the others
// is the machine's busy CPU time (/proc/stat) less this process's own CPU time, over the last interval.
#pragma once

#include <functional>
#include <optional>
#include <string_view>

namespace mpsv {

// Cumulative CPU times at one instant, in seconds.
struct CpuSample {
  double wall = 0.0;          // a monotonic clock
  double machine_busy = 0.0;  // every CPU's non-idle time (user, nice, system, irq, softirq, steal)
  double own = 0.0;           // this process's user and system time
  int cpus = 1;               // CPUs online
};

// The busy time in clock ticks from the first line of /proc/stat ("cpu  user nice system idle iowait irq softirq
// steal ..."); nothing when the text is not in that form.
std::optional<double> machineBusyTicks(std::string_view proc_stat);

// The sample of this machine and process now; nothing where /proc/stat cannot be read.
std::optional<CpuSample> sampleCpu();

// Threads for a team when the other processes keep `others_busy` CPUs busy: the cores left, a core counting as free
// once three quarters of it are, at least one and at most max_threads.
int teamSizeFor(int max_threads, int cpus, double others_busy);

// Seconds on a monotonic clock.
double monotonicSeconds();

class LoadAwareTeams {
 public:
  using Sampler = std::function<std::optional<CpuSample>()>;
  using Clock = std::function<double()>;
  // max_threads: the most the run may use (OpenMP's limit). The load is first read after first_interval_seconds
  // (short: on a busy machine every step at too many threads stalls), then every interval_seconds; between readings
  // update() only reads the clock.
  explicit LoadAwareTeams(int max_threads, Sampler sampler = sampleCpu, double interval_seconds = 1.0,
                          double first_interval_seconds = 0.1, Clock clock = monotonicSeconds);
  // The team size for the next piece of work: max_threads until a first interval has passed, or where the machine
  // cannot be sampled.
  int update();
  int threads() const { return threads_; }

 private:
  int max_threads_;
  Sampler sampler_;
  Clock clock_;
  double interval_;
  double next_interval_;
  std::optional<CpuSample> last_;
  int threads_;
};

}  // namespace mpsv
