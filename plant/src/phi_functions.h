#pragma once
// phi_k(z) = sum_j z^j / (j + k)!, the weights of exponential integrators:
// phi_1(z) = (e^z - 1) / z, phi_2 = (e^z - 1 - z) / z^2, phi_3 = (e^z - 1 - z -
// z^2/2) / z^3. Near z = 0 those quotients cancel, so there the series is
// summed instead: below |z| = 0.2 its terms past z^9 are under 1e-15 of
// phi_3, and above it the quotients are good to about 2e-14.
#include <array>
#include <cmath>

namespace plant {

struct PhiFunctions {
  double phi1;
  double phi2;
  double phi3;
};

/// expm1_z = e^z - 1, which the caller has (std::expm1, or from e^(z/2)).
inline PhiFunctions Phi(double z, double expm1_z) {
  PhiFunctions p{};
  if (std::abs(z) < 0.2) {
    // 1/(j+3)! for j = 0..9, by Horner.
    static constexpr std::array<double, 10> kC{1.0 / 6,        1.0 / 24,       1.0 / 120,    1.0 / 720,
                                               1.0 / 5040,     1.0 / 40320,    1.0 / 362880, 1.0 / 3628800,
                                               1.0 / 39916800, 1.0 / 479001600};
    double sum = kC[9];
    for (int j = 8; j >= 0; --j) sum = kC[std::size_t(j)] + z * sum;
    p.phi3 = sum;
    p.phi2 = 0.5 + z * p.phi3;
    p.phi1 = 1.0 + z * p.phi2;
  } else {
    p.phi1 = expm1_z / z;
    p.phi2 = (expm1_z - z) / (z * z);
    p.phi3 = (expm1_z - z - 0.5 * z * z) / (z * z * z);
  }
  return p;
}

}  // namespace plant
