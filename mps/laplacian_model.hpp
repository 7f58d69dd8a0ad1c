// Laplacian models of the pressure Poisson equation, one class each, chosen by the scene ([mps.laplacian] scheme).
// A model is a pair coefficient: <lap phi>_i = sum_j c(r_ij) (phi_j - phi_i), with c normalised on the initial
// square lattice so that the Laplacian of a quadratic field is exact there (tests/unit/improved_schemes_test.cpp).
#pragma once

#include <memory>
#include <string>

#include "mps/neighbours.hpp"
#include "mps/scheme_registry.hpp"
#include "scene/scene.hpp"

namespace mpsv::mps {

class LaplacianModel {
 public:
  virtual ~LaplacianModel() = default;
  // c(r) in 1/m^2 per unit of (phi_j - phi_i); 0 at and beyond the model's radius.
  virtual double coefficient(double r) const = 0;
  // c(r) of every pair of `pairs` into c[0 ..]: one call per row of the PPE instead of one per pair.
  virtual void rowCoefficients(const PairSpan& pairs, double* c) const = 0;
  virtual double radius() const = 0;
  virtual std::string describe() const = 0;
};

// The base of each model: the model's non-virtual coefficientAt(r) gives both forms above.
template <class Model>
class LaplacianModelOf : public LaplacianModel {
 public:
  double coefficient(double r) const final { return self().coefficientAt(r); }
  void rowCoefficients(const PairSpan& pairs, double* c) const final {
    for (const Neighbour& nb : pairs) *c++ = self().coefficientAt(nb.r);
  }

 private:
  const Model& self() const { return static_cast<const Model&>(*this); }
};

template <>
struct SchemeKind<LaplacianModel> {
  static constexpr const char* table = "mps.laplacian";
  static constexpr const char* what = "Laplacian model";
  static constexpr const char* fallback = "standard";
};
using LaplacianModelRegistry = SchemeRegistry<LaplacianModel>;

#define MPSV_REGISTER_LAPLACIAN_MODEL(Class, name, summary) \
  MPSV_REGISTER_SCHEME(::mpsv::mps::LaplacianModel, Class, name, summary)

}  // namespace mpsv::mps
