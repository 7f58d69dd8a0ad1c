#include "util/load_aware_teams.hpp"

#include <gtest/gtest.h>

#include <vector>

using mpsv::CpuSample;
using mpsv::LoadAwareTeams;

TEST(LoadAwareTeams, BusyTimeIsEveryFieldButIdleAndIowait) {
  // user nice system idle iowait irq softirq steal guest guest_nice
  const auto busy = mpsv::machineBusyTicks("cpu  100 5 50 1000 20 3 2 7 0 0\ncpu0 50 2 25 500 10 1 1 3 0 0\n");
  ASSERT_TRUE(busy.has_value());
  EXPECT_DOUBLE_EQ(*busy, 100 + 5 + 50 + 3 + 2 + 7);
  EXPECT_FALSE(mpsv::machineBusyTicks("intr 12 3 4").has_value());
  EXPECT_FALSE(mpsv::machineBusyTicks("cpu  100 5 50").has_value());
}

TEST(LoadAwareTeams, TheTeamTakesTheCoresOtherProcessesLeave) {
  EXPECT_EQ(mpsv::teamSizeFor(2, 2, 0.0), 2);
  EXPECT_EQ(mpsv::teamSizeFor(2, 2, 0.2), 2);  // a core three-quarters free counts
  EXPECT_EQ(mpsv::teamSizeFor(2, 2, 0.4), 1);
  EXPECT_EQ(mpsv::teamSizeFor(2, 2, 1.0), 1);
  EXPECT_EQ(mpsv::teamSizeFor(2, 2, 3.0), 1);   // never fewer than one
  EXPECT_EQ(mpsv::teamSizeFor(4, 16, 2.0), 4);  // never more than the limit
  EXPECT_EQ(mpsv::teamSizeFor(16, 16, 2.0), 14);
}

TEST(LoadAwareTeams, OwnThreadsDoNotCountAsLoadAndABusyNeighbourHalvesTheTeam) {
  // Scripted samples of a two-core machine, one a second: this run alone on both cores, then another process
  // busy on one core beside this run's single thread, then alone again.
  // clang-format off
  std::vector<CpuSample> samples = {
      {0.0, 0.0, 0.0, 2},
      {1.0, 2.0, 1.98, 2},  // the machine's busy time is this run's own: 2 threads
      {2.0, 4.0, 3.3, 2},   // another process took 0.7 of a core: 1 thread
      {3.0, 6.0, 4.3, 2},   // still busy beside this run's one thread
      {4.0, 7.0, 5.28, 2},  // the other process has stopped: 2 threads again
  };
  // clang-format on
  std::size_t next = 0;
  auto sample = [&] { return samples[std::min(next, samples.size() - 1)]; };
  LoadAwareTeams teams(
      2, [&]() -> std::optional<CpuSample> { return sample(); }, 1.0, 1.0, [&] { return sample().wall; });
  EXPECT_EQ(teams.update(), 2);  // before a first interval
  const std::vector<int> expected = {2, 1, 1, 2};
  for (int want : expected) {
    ++next;
    EXPECT_EQ(teams.update(), want) << "sample " << next;
  }
}

TEST(LoadAwareTeams, WithoutSamplesOrBeforeAnIntervalTheLimitHolds) {
  LoadAwareTeams blind(2, []() -> std::optional<CpuSample> { return std::nullopt; });
  EXPECT_EQ(blind.update(), 2);
  double wall = 0.0;
  int samples = 0;
  LoadAwareTeams soon(
      2,
      [&]() -> std::optional<CpuSample> {
        ++samples;
        return CpuSample{wall, 10.0 * wall, 0.0, 2};
      },
      1.0, 0.1, [&] { return wall; });
  wall = 0.05;  // fully loaded by others, but half the first interval only: the load is not even read
  EXPECT_EQ(soon.update(), 2);
  EXPECT_EQ(samples, 1);  // the reading at construction
  wall = 0.1;             // the first interval, a tenth of a second
  EXPECT_EQ(soon.update(), 1);
  EXPECT_EQ(samples, 2);
  wall = 0.2;  // later ones take a second: until then only the clock is read
  EXPECT_EQ(soon.update(), 1);
  EXPECT_EQ(samples, 2);
}

TEST(LoadAwareTeams, ThisMachineCanBeSampled) {
  const auto s = mpsv::sampleCpu();
  ASSERT_TRUE(s.has_value());
  EXPECT_GE(s->cpus, 1);
  EXPECT_GT(s->machine_busy, 0.0);
  EXPECT_GE(s->own, 0.0);
}
