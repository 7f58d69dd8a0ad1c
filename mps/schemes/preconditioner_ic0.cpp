// "ic0": the zero-fill incomplete Cholesky of the classic ICCG (mps/ic0.hpp), [mps] ic_blocks diagonal blocks.
#include "mps/ic0.hpp"

namespace mpsv::mps {
namespace {

class SceneIncompleteCholesky final : public ZeroFillIncompleteCholesky {
 public:
  explicit SceneIncompleteCholesky(const Scene& scene) : ZeroFillIncompleteCholesky(scene.mps.ic_blocks) {}
};

}  // namespace
MPSV_REGISTER_PRECONDITIONER(SceneIncompleteCholesky, "ic0");
}  // namespace mpsv::mps
