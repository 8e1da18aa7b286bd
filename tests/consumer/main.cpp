// An outside project: links kinsph::kinsph found through find_package and uses it.
#include <kinsph.hpp>

#include <cmath>
#include <cstdio>

int main() {
  kinsph::ParticleStore store(3);
  store.set_uniform_width(0.5);
  const Eigen::Matrix3d k = kinsph::Flow::elongation(2.0).kappa(0.0);
  if (store.size() != 3 || std::abs(k.trace()) > 0) return 1;
  std::puts("consumer linked kinsph");
  return 0;
}
