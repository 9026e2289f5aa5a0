#include "geometry/fourier_profile.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace slipscale::geometry {

namespace {
constexpr double two_pi = 6.283185307179586476925287;
}

FourierProfile::FourierProfile(double length, std::vector<Mode> modes)
    : length_(length), modes_(std::move(modes)) {
  if (!(length > 0.0)) throw std::invalid_argument("FourierProfile: length must be positive");
  for (const Mode& m : modes_)
    if (m.k < 1) throw std::invalid_argument("FourierProfile: wavenumber index must be >= 1");
}

FourierProfile FourierProfile::cosine(double length, double wavelength, double rms, double sign) {
  const double ratio = length / wavelength;
  const int k = static_cast<int>(std::lround(ratio));
  if (k < 1 || std::abs(ratio - k) > 1e-12 * ratio) {
    std::ostringstream msg;
    msg << "FourierProfile::cosine: wavelength " << wavelength << " does not divide the sample "
        << "length " << length << "; allowed: length/wavelength a positive integer";
    throw std::invalid_argument(msg.str());
  }
  return FourierProfile(length, {{k, sign * std::sqrt(2.0) * rms, 0.0}});
}

FourierProfile FourierProfile::random_self_affine(double length, double shortest_wavelength,
                                                  double rms, double hurst, std::uint64_t seed) {
  const int kmax = static_cast<int>(std::floor(length / shortest_wavelength + 1e-9));
  if (kmax < 1)
    throw std::invalid_argument(
        "FourierProfile::random_self_affine: shortest wavelength exceeds "
        "the sample length");
  // The realization depends on (seed, size): mix the length into the generator's seed.
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(std::llround(length * 1e6))};
  std::mt19937_64 gen(seq);
  // Box–Muller on the raw engine output: the same numbers on every standard library.
  auto uniform = [&gen]() { return (static_cast<double>(gen() >> 11) + 0.5) * 0x1.0p-53; };
  std::vector<Mode> modes;
  double sum = 0.0;
  for (int k = 1; k <= kmax; ++k) {
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double phi = two_pi * uniform();
    // 1D self-affine power spectrum C(q) ~ q^{-(1+2H)}: amplitude ~ k^{-(1/2+H)}.
    const double s = std::pow(static_cast<double>(k), -(0.5 + hurst));
    modes.push_back({k, s * r * std::cos(phi), s * r * std::sin(phi)});
    sum += 0.5 * s * s * r * r;
  }
  const double scale = rms / std::sqrt(sum);
  for (Mode& m : modes) {
    m.a *= scale;
    m.b *= scale;
  }
  return FourierProfile(length, std::move(modes));
}

double FourierProfile::operator()(double x) const {
  double z = 0.0;
  for (const Mode& m : modes_) {
    const double w = two_pi * m.k / length_;
    z += m.a * std::cos(w * x) + m.b * std::sin(w * x);
  }
  return z;
}

double FourierProfile::derivative(double x) const {
  double dz = 0.0;
  for (const Mode& m : modes_) {
    const double w = two_pi * m.k / length_;
    dz += w * (-m.a * std::sin(w * x) + m.b * std::cos(w * x));
  }
  return dz;
}

double FourierProfile::rms() const {
  double s = 0.0;
  for (const Mode& m : modes_) s += 0.5 * (m.a * m.a + m.b * m.b);
  return std::sqrt(s);
}

double FourierProfile::extremum(double sign) const {
  if (modes_.empty()) return 0.0;
  int kmax = 1;
  for (const Mode& m : modes_) kmax = std::max(kmax, m.k);
  const int n = 64 * kmax;
  double best = -1e300, xbest = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = length_ * i / n;
    const double v = sign * (*this)(x);
    if (v > best) best = v, xbest = x;
  }
  // Newton on z'(x) = 0 with a finite-difference second derivative.
  double x = xbest;
  const double h = length_ / (1e4 * kmax);
  for (int it = 0; it < 20; ++it) {
    const double d1 = derivative(x);
    const double d2 = (derivative(x + h) - derivative(x - h)) / (2 * h);
    if (d2 == 0.0) break;
    const double step = d1 / d2;
    if (std::abs(step) > length_ / n) break;
    x -= step;
    if (std::abs(step) < 1e-15 * length_) break;
  }
  return std::max(best, sign * (*this)(x)) * sign;
}

double FourierProfile::min() const {
  return extremum(-1.0);
}
double FourierProfile::max() const {
  return extremum(1.0);
}

}  // namespace slipscale::geometry
