#pragma once
/// \file nitsche_contact.hpp
/// \brief The thermal contact integrated within elements (issue 12; DESIGN.md §1.5; paper
/// (2.14), (5.16)): the Robin interface condition q = hᶜ ϑ_c, hᶜ = k_c p^a, imposed by Nitsche's
/// method for general (Robin) conditions (Juntunen & Stenberg 2009, Math. Comp. 78) at every
/// mortar integration point in contact, with the slave's normal flux σ = k ∇θ_s·n.
///
/// With ε = 1/hᶜ and the stabilization length s = c h_n/k (h_n the slave element's thickness
/// normal to the face) the interface adds, over the conducting set χ,
///   ∫_χ [ α ϑ_c [v] − β (σ(θ) [v] + ϑ_c σ(v)) − δ σ(θ) σ(v) ] dγ,
///   α = 1/(ε + s),  β = s/(ε + s),  δ = ε s/(ε + s),   ϑ_c = [θ] = θ_s − θ_m at the point,
/// consistent for every hᶜ ∈ [0, ∞] and uniformly stable for c below the inverse trace bound:
/// no constraint per control point (the nodal scheme's edge switches) and no penalty locking as
/// k_c grows. The heat leaving the slave, α ϑ_c − β σ(θ) per unit length, enters the master
/// exactly (a uniform test function has no jump and no flux).
///
/// The conducting set χ: points with interpolated pressure p_h = Σ_A N_A p_A > 0 and a closed
/// pointwise gap, so that it ends within an element and does not bridge open gaps. Closed means
/// g_N ≤ max(gap tolerance, the largest g_N at points whose slave functions are all active):
/// inside a contact spot the pointwise mortar gap oscillates by about the gap one element
/// beyond its edge (±1e-3 µm at 20 quartic elements per 10 µm, constriction.md), and a fixed
/// tolerance would open holes there.

#include <vector>

#include "contact/mortar_contact.hpp"
#include "geometry/patch.hpp"

namespace slipscale::thermal {

struct NitscheSettings {
  double k_c = 10.0, exponent = 1.0;
  double conductivity = 1.0;    ///< the slave's k
  double gap_tolerance = 1e-4;  ///< g_N at or below this closes a point (µm)
  /// c of s = c h_n/k. The interface form is ‖∇v‖² + α‖[v] − sσ‖² − s‖σ‖² at v = θ, and on a
  /// rectangular degree-P element ‖∂_n v‖²_face ≤ (P²/h_n) ‖∇v‖²_element (sharp, any aspect
  /// ratio): coercive for c < 1/P². Scenes may set c < 1/(4P²), a factor 4 of margin for the
  /// curved and sheared elements of rough samples (docs/verification/constriction.md).
  double stabilization = 1.0 / 128.0;
};

/// \brief The dense block and what the results need, over the local nodes
/// [slave face row (ns), master face row (nm), slave second row (ns)].
struct NitscheContact {
  int ns = 0, nm = 0;
  std::vector<double> K;  ///< row-major (2ns + nm)²
  /// Per conducting point: the jump's and the flux's coefficients (local nodes), α, β, dγ.
  struct Row {
    std::vector<std::pair<int, double>> jump, flux;
    double alpha = 0.0, beta = 0.0, dgamma = 0.0;
  };
  std::vector<Row> rows;
  double conducting_length = 0.0, total_length = 0.0;  ///< ∫_χ dγ and ∫ dγ (current)
};

/// \param face_u, row1_u current displacements (x, y interleaved) of the slave's face row and
/// second row of control points, by column
NitscheContact nitsche_contact(const std::vector<contact::MortarContact::InterfacePoint>& points,
                               const std::vector<double>& pressure, int nm,
                               const geometry::Patch& slave, const std::vector<double>& face_u,
                               const std::vector<double>& row1_u, const NitscheSettings& st);

/// \brief Heat leaving the slave through the interface, Σ (α ϑ_c − β σ) dγ, and the mean jump
/// over χ, at local nodal temperatures θ (the block's order).
struct NitscheResults {
  double heat = 0.0, mean_jump = 0.0;
};
NitscheResults nitsche_results(const NitscheContact& nc, const std::vector<double>& theta);

}  // namespace slipscale::thermal
