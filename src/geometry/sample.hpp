#pragma once
/// \file sample.hpp
/// \brief The two-body micromechanical sample of DESIGN.md §1.2: slave (body 0, upper) and
/// master (body 1, lower), with the rough profiles.

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/patch.hpp"

namespace slipscale::geometry {

/// \brief Roughness families of DESIGN.md §1.2.
struct RoughnessSpec {
  std::string type = "unilateral";  ///< flat | unilateral | bilateral | random
  double wavelength = 10.0;         ///< L₀
  double rms = 1.5;                 ///< σ⁽¹⁾ (periodic) or the periodic value before halving
  double master_ratio = 7.5;        ///< σ⁽²⁾ = σ⁽¹⁾ / master_ratio (bilateral, random)
  int master_harmonic = 3;          ///< master cosine wavelength L₀ / master_harmonic
  bool swapped = false;             ///< exchange the slave and master profiles
  double hurst = 0.8;               ///< random: Hurst exponent
  double shortest_wavelength_ratio = 4.0;  ///< random: shortest wavelength L₀ / ratio
  std::uint64_t seed = 1;                  ///< random: realization
};

/// \brief Discretization of one body.
struct BodyMesh {
  int degree = 4;
  int nx = 15;
  int ny = 9;
};

struct SampleSpec {
  double length = 10.0;  ///< L (period)
  double height = 6.0;   ///< H⁽ˡ⁾
  BodyMesh slave, master;
  RoughnessSpec roughness;
};

/// \brief Slave and master profiles z⁽¹⁾, z⁽²⁾ for a roughness specification.
std::pair<FourierProfile, FourierProfile> make_profiles(const RoughnessSpec& r, double length);

/// \brief The two bodies. The slave's lowest point touches the master's highest.
struct Sample {
  std::vector<Patch> bodies;  ///< [0] slave, [1] master
  FourierProfile slave_surface, master_surface;
  double slave_offset = 0.0;  ///< y of the slave surface's mean line
  double height = 0.0;
};

Sample build_sample(const SampleSpec& spec);

}  // namespace slipscale::geometry
