#pragma once
/// \file fourier_profile.hpp
/// \brief Rough surface profiles z(x), exactly periodic on the sample length (DESIGN.md §1.2).

#include <cstdint>
#include <vector>

namespace slipscale::geometry {

/// \brief A trigonometric polynomial z(x) = Σ_k a_k cos(2πkx/L) + b_k sin(2πkx/L).
///
/// Every profile of DESIGN.md §1.2 is one: the unilateral and bilateral cosines have a single
/// mode; the random profile is a seeded self-affine Fourier synthesis. Periodicity on L holds by
/// construction and the RMS follows from Parseval exactly: rms² = Σ_k (a_k² + b_k²)/2.
class FourierProfile {
 public:
  struct Mode {
    int k;     ///< wavenumber index: wavelength L/k
    double a;  ///< cosine amplitude
    double b;  ///< sine amplitude
  };

  FourierProfile() = default;
  FourierProfile(double length, std::vector<Mode> modes);

  /// \brief Flat profile z = 0.
  static FourierProfile flat(double length) { return FourierProfile(length, {}); }
  /// \brief z = amplitude_sign · √2 σ cos(2π x / wavelength); wavelength must divide length.
  static FourierProfile cosine(double length, double wavelength, double rms, double sign);
  /// \brief Gaussian self-affine profile (Hurst exponent `hurst`) with wavelengths from
  /// `length` down to `shortest_wavelength`, scaled to `rms` exactly. Phases and amplitudes are
  /// drawn from (seed, length), so a realization is reproducible.
  static FourierProfile random_self_affine(double length, double shortest_wavelength, double rms,
                                           double hurst, std::uint64_t seed);

  double length() const { return length_; }
  const std::vector<Mode>& modes() const { return modes_; }
  double operator()(double x) const;
  double derivative(double x) const;
  /// \brief Exact RMS about the mean (Parseval); the mean is zero by construction.
  double rms() const;
  /// \brief Exact minimum and maximum, located by sampling and Newton refinement.
  double min() const;
  double max() const;

 private:
  double extremum(double sign) const;
  double length_ = 1.0;
  std::vector<Mode> modes_;
};

}  // namespace slipscale::geometry
