// Higher-order Laplacian (Khayyer & Gotoh 2010, Coastal Eng. J. 52): the divergence of the MPS gradient taken
// analytically instead of the weighted-average form. For w = re/r - 1 in 2D the pair term is
// (phi_j - phi_i) (3 - d) re / r^3 (Khayyer & Gotoh's 2D form up to its constant). Their constant is 1/n0; we
// normalise on the initial lattice instead, c(r) = (2d / sum_j re/r_j) re/r^3, which makes the Laplacian of a
// quadratic exact on the lattice (the same role lambda plays in the standard model).
#include <fmt/format.h>

#include "mps/kernel.hpp"
#include "mps/laplacian_model.hpp"
#include "mps/operators.hpp"

namespace mpsv::mps {
namespace {

class HigherOrderLaplacian final : public LaplacianModelOf<HigherOrderLaplacian> {
 public:
  explicit HigherOrderLaplacian(const Scene& s)
      : re_(s.mps.re_laplacian * s.mps.l0), factor_(2.0 * kDim / latticeConstants(s.mps.l0, re_).sum_re_over_r) {}
  double coefficientAt(double r) const { return (r > 0.0 && r < re_) ? factor_ * re_ / (r * r * r) : 0.0; }
  double radius() const override { return re_; }
  std::string describe() const override {
    return fmt::format("higher-order Laplacian (Khayyer & Gotoh 2010) ~ re/r^3, lattice-normalised, re = {:.4g} m",
                       re_);
  }

 private:
  double re_, factor_;
};

}  // namespace
MPSV_REGISTER_LAPLACIAN_MODEL(HigherOrderLaplacian, "hl",
                              "higher-order Laplacian (Khayyer & Gotoh 2010), normalised on the lattice");
}  // namespace mpsv::mps
