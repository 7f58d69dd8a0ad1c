// Run-up convergence (label open: not met; CI excludes it): both extrapolated overflows within 5 %
// (tests/foam/runup_convergence.hpp), the cell code at 10, 7 and 5 mm.
// - H = 0.05 m (about 35 minutes): MPS at 10, 5 and 2.5 mm, five runs per rung (the round-off spread of a few
//   hundred overflowing particles is of the size of the differences between rungs). The MPS extrapolation lies
//   about 13 % below the cell code's, which its replicas' bootstrap range still reaches (docs/results.md 12.9).
// - H = 0.10 m (hours): MPS at 5, 2.5 and 1.25 mm (its 10-5-2.5 mm ladder converges too slowly for an estimate).
//   It fails on two counts (docs/results.md 12.6): the 1.25 mm MPS run diverges at t = 3.74 s in the reservoir's
//   pool, and the MPS overflow converges about 5 % below interFoam's and 8 % below interIsoFoam's extrapolated
//   value, the difference formed in the drainage after t = 2 s.
#include "tests/foam/runup_convergence.hpp"

namespace {
using namespace mpsv::foamtest;

TEST(RunupConvergence, ExtrapolatedOverflowsAgreeWithinFivePercentAtH005) {
  MPSV_REQUIRE_OPENFOAM();
  expectRunupConvergedAndAgreeing(0.05, "0.01,0.005,0.0025", 5);
}

TEST(RunupConvergence, ExtrapolatedOverflowsAgreeWithinFivePercentAtH010) {
  MPSV_REQUIRE_OPENFOAM();
  expectRunupConvergedAndAgreeing(0.10, "0.005,0.0025,0.00125", 1);
}

}  // namespace
