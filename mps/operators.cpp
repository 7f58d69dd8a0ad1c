#include "mps/operators.hpp"

#include <algorithm>

#include "mps/kernel.hpp"

namespace mpsv::mps {

void numberDensity(const Particles& p, const NeighbourList& nl, double re, std::vector<double>& n) {
  const auto count = static_cast<long>(p.size());
  n.resize(p.size());
#pragma omp parallel
  for (const long i : nl.rowsOfThisThread(0, count)) {
    double sum = 0.0;
    for (const Neighbour& nb : nl.within(i, re)) sum += weight(nb.r, re);
    n[i] = sum;
  }
}

Grad gradientAt(std::size_t i, const Particles& p, const NeighbourList& nl, const std::vector<double>& phi, double re,
                double n0, Partners partners, bool min_reference) {
  double ref = phi[i];
  if (min_reference)
    for (const Neighbour& nb : nl.within(i, re))
      if (nb.r < re && takesPart(p, nb.j, partners)) ref = std::min(ref, phi[nb.j]);
  double gx = 0.0, gy = 0.0;
  for (const Neighbour& nb : nl.within(i, re)) {
    if (nb.r >= re || !takesPart(p, nb.j, partners)) continue;
    const double f = (phi[nb.j] - ref) * weight(nb.r, re) / (nb.r * nb.r);
    gx += f * nb.dx;
    gy += f * nb.dy;
  }
  return {kDim / n0 * gx, kDim / n0 * gy};
}

Grad vectorLaplacianAt(std::size_t i, const NeighbourList& nl, const std::vector<double>& u,
                       const std::vector<double>& v, double re, double n0, double lambda) {
  double su = 0.0, sv = 0.0;
  for (const Neighbour& nb : nl.within(i, re))
    if (nb.r < re) {
      const double w = weight(nb.r, re);
      su += (u[nb.j] - u[i]) * w;
      sv += (v[nb.j] - v[i]) * w;
    }
  const double c = 2.0 * kDim / (lambda * n0);
  return {c * su, c * sv};
}

}  // namespace mpsv::mps
