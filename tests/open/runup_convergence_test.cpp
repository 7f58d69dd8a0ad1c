// Run-up convergence at H = 0.05 m (label open: not met; CI excludes it): both extrapolated overflows within 5 %
// (tests/foam/runup_convergence.hpp), MPS at 5, 2.5 and 1.25 mm with two runs per rung, the cell code at 10, 7
// and 5 mm; about 40 minutes. The MPS rungs' means converge (the 1.25 mm rung within 1 % of the 2.5 mm one) to an
// overflow about 16 % below interIsoFoam's extrapolation and 9 % below interFoam's; the two cell solvers differ by
// 9 % themselves (docs/results.md, section 12.13). A ladder from 10 mm extrapolates near the cell code's value only
// through its coarsest rung's scatter of a few dozen overflowing particles.
// With a Navier slip length of 2.5 mm in both codes the two agree, where their opposite answers to the slip cross
// (tests/long, docs/results.md 12.14).
#include "tests/foam/runup_convergence.hpp"

namespace {
using namespace mpsv::foamtest;

TEST(RunupConvergence, ExtrapolatedOverflowsAgreeWithinFivePercentAtH005) {
  MPSV_REQUIRE_OPENFOAM();
  expectRunupConvergedAndAgreeing(0.05, "0.005,0.0025,0.00125", 2);
}

}  // namespace
