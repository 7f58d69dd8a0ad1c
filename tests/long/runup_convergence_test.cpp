// Run-up convergence at H = 0.05 m (label long; CI excludes it; about an hour): MPS at 10, 5 and 2.5 mm and the
// cell code at 10, 7 and 5 mm; both extrapolated overflows within 5 % (tests/foam/runup_convergence.hpp). The
// tables are in docs/results.md, section 12.
#include "tests/foam/runup_convergence.hpp"

namespace {
using namespace mpsv::foamtest;

TEST(RunupConvergence, ExtrapolatedOverflowsAgreeWithinFivePercentAtH005) {
  MPSV_REQUIRE_OPENFOAM();
  expectRunupConvergedAndAgreeing(0.05, "0.01,0.005,0.0025");
}

}  // namespace
