// The standard MPS Laplacian (Koshizuka & Oka 1996): c(r) = (2d / (lambda n0)) w(r), w = re/r - 1, with n0 and
// lambda = sum(w r^2)/sum(w) of the initial lattice at re = [mps] re_laplacian.
#include <fmt/format.h>

#include "mps/kernel.hpp"
#include "mps/laplacian_model.hpp"
#include "mps/operators.hpp"

namespace mpsv::mps {
namespace {

class StandardLaplacian final : public LaplacianModelOf<StandardLaplacian> {
 public:
  explicit StandardLaplacian(const Scene& s) : re_(s.mps.re_laplacian * s.mps.l0) {
    const LatticeConstants c = latticeConstants(s.mps.l0, re_);
    factor_ = 2.0 * kDim / (c.lambda * c.n0);
  }
  double coefficientAt(double r) const { return factor_ * weight(r, re_); }
  double radius() const override { return re_; }
  std::string describe() const override {
    return fmt::format("standard Laplacian (2d/(lambda n0)) w, re = {:.4g} m", re_);
  }

 private:
  double re_, factor_ = 0.0;
};

}  // namespace
MPSV_REGISTER_LAPLACIAN_MODEL(StandardLaplacian, "standard",
                              "standard Laplacian 2d/(lambda n0) sum (p_j - p_i) w (Koshizuka & Oka 1996)");
}  // namespace mpsv::mps
