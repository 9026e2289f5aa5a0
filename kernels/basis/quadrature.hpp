#pragma once
/// \file quadrature.hpp
/// \brief Gauss–Legendre rules on [0, 1] with 1..8 points (device-callable).

#include <Kokkos_Macros.hpp>

namespace slipscale::basis {

/// \brief Maximum number of Gauss points per direction provided.
inline constexpr int max_gauss_points = 8;

/// \brief Point i (0-based) and weight of the n-point Gauss–Legendre rule mapped to [0, 1].
/// Exact for polynomials of degree 2n-1.
KOKKOS_INLINE_FUNCTION void gauss_legendre(int n, int i, double& point, double& weight) {
  // Abscissae on [-1, 1] for the non-negative half, and weights (Abramowitz & Stegun 25.4).
  constexpr double x[8][4] = {
      {0.0, 0, 0, 0},
      {0.5773502691896257645091488, 0, 0, 0},
      {0.0, 0.7745966692414833770358531, 0, 0},
      {0.3399810435848562648026658, 0.8611363115940525752239465, 0, 0},
      {0.0, 0.5384693101056830910363144, 0.9061798459386639927976269, 0},
      {0.2386191860831969086305017, 0.6612093864662645136613996, 0.9324695142031520278123016, 0},
      {0.0, 0.4058451513773971669066064, 0.7415311855993944398638648, 0.9491079123427585245261897},
      {0.1834346424956498049394761, 0.5255324099163289858177390, 0.7966664774136267395915539,
       0.9602898564975362316835609}};
  constexpr double w[8][4] = {
      {2.0, 0, 0, 0},
      {1.0, 0, 0, 0},
      {0.8888888888888888888888889, 0.5555555555555555555555556, 0, 0},
      {0.6521451548625461426269361, 0.3478548451374538573730639, 0, 0},
      {0.5688888888888888888888889, 0.4786286704993664680412915, 0.2369268850561890875142640, 0},
      {0.4679139345726910473898703, 0.3607615730481386075698335, 0.1713244923791703450402961, 0},
      {0.4179591836734693877551020, 0.3818300505051189449503698, 0.2797053914892766679014678,
       0.1294849661688696932706114},
      {0.3626837833783619829651504, 0.3137066458778872873379622, 0.2223810344533744705443560,
       0.1012285362903762591525314}};
  const int half = n / 2;
  const bool odd = (n % 2) == 1;
  // Points ordered from -1 to 1.
  double xi, wi;
  if (odd) {
    const int k = i - half;  // -half..half
    const int m = k < 0 ? -k : k;
    xi = (k < 0 ? -1.0 : 1.0) * x[n - 1][m];
    wi = w[n - 1][m];
  } else {
    const int k = i < half ? half - 1 - i : i - half;
    xi = (i < half ? -1.0 : 1.0) * x[n - 1][k];
    wi = w[n - 1][k];
  }
  point = 0.5 * (xi + 1.0);
  weight = 0.5 * wi;
}

}  // namespace slipscale::basis
