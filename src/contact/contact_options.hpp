#pragma once
/// \file contact_options.hpp
/// \brief Settings of the mortar contact (DESIGN.md §1.5), free of Trilinos headers.

namespace slipscale::contact {

enum class Enforcement { augmented_lagrangian, penalty };

/// \brief The scene's name of an enforcement method.
inline const char* enforcement_name(Enforcement e) {
  return e == Enforcement::penalty ? "penalty" : "augmented_lagrangian";
}

struct ContactOptions {
  Enforcement enforcement = Enforcement::augmented_lagrangian;
  double penalty = 1000.0;          ///< ε_N (MPa/µm)
  double tangential_penalty = 0.0;  ///< ε_T (MPa/µm); 0: the same as ε_N
  double friction = 0.2;            ///< Coulomb coefficient k₀ (DESIGN.md §1.5 default)
  double tolerance = 1e-4;          ///< AL: largest constraint violation accepted (µm)
  int max_augmentations = 50;       ///< AL: Uzawa updates per step before it counts as failed
  /// AL: factor on ε_N and ε_T after an update that does not reduce the violation fourfold
  /// (method of multipliers with penalty growth); 1: never grow.
  double penalty_growth = 10.0;
  double max_penalty_factor = 1000.0;  ///< AL: largest total growth within one step
  int gauss_points = 0;                ///< per mortar segment (≤ 8); 0: min(PS + PM + 2, 8)
  /// AL: each ramp step starts from the normal multipliers extrapolated linearly in time from
  /// the last two steps' (problems/sliding.cpp, predict_multipliers), not from the last step's.
  bool ramp_multiplier_trend = false;
};

}  // namespace slipscale::contact
