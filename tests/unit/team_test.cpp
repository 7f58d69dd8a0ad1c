// The loops that CG and its preconditioner share in one OpenMP team (mps/team.hpp).
#include "mps/team.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>

namespace {

using mpsv::mps::team::SumParts;

// Sum k of the chunks c in [0, chunks) of k + c, exactly representable, added in chunk order.
double expectedSum(long k, long chunks) { return static_cast<double>(chunks * k + chunks * (chunks - 1) / 2); }

}  // namespace

TEST(TeamSum, ManySumsInARowEachGiveEveryThreadTheirOwnTotal) {
  // Sums one after another with nothing between them, so that a thread that is quick through one writes the next
  // one's parts while another may still be reading: with a single buffer and no barrier after the reading, some
  // thread of a team larger than the machine's cores reads a part of the next sum within these rounds.
  constexpr long kChunks = 64;
  constexpr long kSums = 20000;
  SumParts parts(kChunks);
  std::atomic<long> wrong{0};
  omp_set_dynamic(0);
#pragma omp parallel num_threads(4)
  {
    int turn = 0;
    for (long k = 0; k < kSums; ++k) {
      const double s = mpsv::mps::team::sum(kChunks, parts, turn, [&](long c) { return static_cast<double>(k + c); });
      if (s != expectedSum(k, kChunks)) wrong.fetch_add(1, std::memory_order_relaxed);
    }
  }
  EXPECT_EQ(wrong.load(), 0) << "sums read parts of another sum";
}

TEST(TeamSum, OutsideATeamASumIsThePlainSerialSum) {
  SumParts parts(5);
  int turn = 0;
  for (long k = 0; k < 3; ++k)
    EXPECT_EQ(mpsv::mps::team::sum(5, parts, turn, [&](long c) { return static_cast<double>(k + c); }),
              expectedSum(k, 5));
}
