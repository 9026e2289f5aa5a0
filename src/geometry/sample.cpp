#include "geometry/sample.hpp"

#include <stdexcept>

namespace slipscale::geometry {

std::pair<FourierProfile, FourierProfile> make_profiles(const RoughnessSpec& r, double L) {
  FourierProfile slave = FourierProfile::flat(L), master = FourierProfile::flat(L);
  if (r.type == "flat") {
  } else if (r.type == "unilateral" || r.type == "bilateral") {
    // Slave z = −√2 σ⁽¹⁾ cos(2πx/L₀); bilateral master z = √2 σ⁽²⁾ cos(2π·3x/L₀).
    slave = FourierProfile::cosine(L, r.wavelength, r.rms, -1.0);
    if (r.type == "bilateral")
      master =
          FourierProfile::cosine(L, r.wavelength / r.master_harmonic, r.rms / r.master_ratio, 1.0);
  } else if (r.type == "random") {
    // RMS halved relative to the periodic case (paper §6.4).
    const double lmin = r.wavelength / r.shortest_wavelength_ratio;
    slave = FourierProfile::random_self_affine(L, lmin, 0.5 * r.rms, r.hurst, r.seed);
    master = FourierProfile::random_self_affine(L, lmin, 0.5 * r.rms / r.master_ratio, r.hurst,
                                                r.seed + 0x9E3779B97F4A7C15ull);
  } else {
    throw std::invalid_argument("make_profiles: roughness type '" + r.type +
                                "'; allowed: flat, unilateral, bilateral, random");
  }
  if (r.swapped) {
    // The slave takes the master's shape and vice versa; a profile keeps its orientation
    // relative to its own body (asperities point at the other body).
    std::vector<FourierProfile::Mode> ms = master.modes(), mm = slave.modes();
    for (auto& m : ms) m.a = -m.a, m.b = -m.b;
    for (auto& m : mm) m.a = -m.a, m.b = -m.b;
    return {FourierProfile(L, ms), FourierProfile(L, mm)};
  }
  return {slave, master};
}

Sample build_sample(const SampleSpec& spec) {
  Sample s;
  auto [zs, zm] = make_profiles(spec.roughness, spec.length);
  s.slave_surface = zs;
  s.master_surface = zm;
  s.height = spec.height;
  // Touching: min over x of the slave surface equals the master's maximum.
  s.slave_offset = zm.max() - zs.min();
  const FourierProfile flat = FourierProfile::flat(spec.length);
  s.bodies.emplace_back(spec.slave.degree, spec.slave.nx, spec.slave.ny, spec.length,
                        FaceShape{zs, s.slave_offset},
                        FaceShape{flat, s.slave_offset + spec.height});
  s.bodies.emplace_back(spec.master.degree, spec.master.nx, spec.master.ny, spec.length,
                        FaceShape{flat, -spec.height}, FaceShape{zm, 0.0});
  return s;
}

}  // namespace slipscale::geometry
