// Run-up convergence at H = 0.10 m (label open: not met; hours): MPS at 5, 2.5 and 1.25 mm (its 10-5-2.5 mm ladder
// converges too slowly for an estimate) and the cell code at 10, 7 and 5 mm; both extrapolated overflows within
// 5 % (tests/foam/runup_convergence.hpp). It fails on two counts (docs/results.md 12.6): the 1.25 mm MPS run
// diverges at t = 3.74 s in the reservoir's pool, and the MPS overflow converges about 5 % below interFoam's and
// 8 % below interIsoFoam's extrapolated value, the difference formed in the drainage after t = 2 s.
#include "tests/foam/runup_convergence.hpp"

namespace {
using namespace mpsv::foamtest;

TEST(RunupConvergence, ExtrapolatedOverflowsAgreeWithinFivePercentAtH010) {
  MPSV_REQUIRE_OPENFOAM();
  expectRunupConvergedAndAgreeing(0.10, "0.005,0.0025,0.00125");
}

}  // namespace
