#pragma once
/// \file mortar_contact.hpp
/// \brief Mortar frictional contact between the slave's rough face (body 0, η = 0) and the
/// master's surface (body 1, η = 1) with periodic embedding (DESIGN.md §1.2, §1.5; paper §2.2,
/// §5.2): constraints on the mortar-weighted gap g̃_A and slip increment s̃_A of every slave
/// control point, enforced by the augmented Lagrangian method (Uzawa) or pure penalty, Coulomb
/// friction by a return map, consistent tangent from nested Sacado AD of the segment integrand.

#include <memory>
#include <string>
#include <vector>

#include "assembly/fe_system.hpp"
#include "contact/contact_options.hpp"
#include "contact/surface_curve.hpp"

namespace slipscale::contact {

namespace detail {
struct MortarPoint;  // one mortar integration point's plain data (mortar_contact.cpp)
}

/// \brief Per slave control point A, with w_A⁰ the reference mortar weight:
///   normal:     p_A = ⟨λ_A − ε_N g̃_A/w_A⁰⟩ (pressure, force per unit slave length);
///   tangential: trial τ_A = λ_T,A + ε_T s̃_A/w_A⁰, t_A = τ_A if |τ_A| ≤ k₀ p_A (stick), else
///   t_A = k₀ p_A sign τ_A (slip) — the friction traction on the slave is −t_A along the master.
/// Residual R = Σ_A (−p_A ∂g̃_A + t_A ∂s̃_A); tangent its exact derivative (non-symmetric in
/// slip). λ_T,A starts every step at the converged traction of the previous one; with pure
/// penalty both multipliers stay fixed within the step (λ_N = 0: classical penalty friction).
class MortarContact {
 public:
  MortarContact(const assembly::Discretization& d, Teuchos::RCP<const Map> owned_map,
                const ContactOptions& options);
  MortarContact(const MortarContact&) = delete;  // holds a cache of its own evaluations
  MortarContact& operator=(const MortarContact&) = delete;

  /// \brief The face dofs (slave bottom row, master top row): the all-to-all graph block.
  static std::vector<GO> face_dofs(const assembly::Discretization& d);
  const ContactOptions& options() const { return opt_; }

  /// \brief Start a step from the converged displacement u_n: the slip s̃ is measured from it.
  void begin_step(const Vector& u_old);
  /// \brief The same from face displacements (face_dofs order).
  void begin_step(const std::vector<double>& fu_old);
  /// \brief Add the contact residual (and tangent) at u to the system's owned objects.
  void add(const Vector& u, assembly::FESystem& sys, Vector& R, bool with_matrix);
  /// \brief The same on the replicated face: face displacements fu (face_dofs order) → the
  /// contact residual Rc and, with_matrix, its dense tangent Kc (row-major, Kc[a n + b] =
  /// ∂Rc_a/∂fu_b). Updates the contact states like add().
  void face_block(const std::vector<double>& fu, std::vector<double>& Rc, std::vector<double>& Kc,
                  bool with_matrix);
  /// \brief The face displacements of u (owned), replicated, in face_dofs order.
  std::vector<double> face_values(const Vector& u) const;
  /// \brief Augmented Lagrangian: λ_N ← p, λ_T ← t; returns the constraint violation of the
  /// last evaluation in length units, max_A max(|p_A − λ_A|/ε_N, |t_A − λ_T,A|/ε_T) (for an
  /// active point the penetration, for a sticking one its slip). Penalty: changes nothing and
  /// returns 0.
  double augment();
  /// \brief Accept the step of length dt: frictional power of the step and traction history.
  void commit(double dt);
  /// \brief The rigid downward shift of the slave (from u; negative: upward) at which the
  /// contact forces Σ p_A w_A⁰ reach `force` (the smallest such shift): an initial guess in
  /// which contact carries the load.
  double rigid_approach(const Vector& u, double force);
  /// \brief The contact force Σ p_A w_A⁰ at u with the current multipliers (p_A from each
  /// point's weighted gap alone, p_A = max(0, λ_A − ε_N g̃_A)), the slave lowered by delta.
  double normal_force(const Vector& u, double delta = 0.0);

  /// \brief The history a step starts from (to restore after a failed step).
  struct Multipliers {
    std::vector<double> normal, tangential, traction_old;
  };
  Multipliers multipliers() const;
  void set_multipliers(const Multipliers& m);
  /// \brief Augmented Lagrangian: λ_N ← max(0, λ_N + r (λ_N − before)), the normal multipliers
  /// extrapolated linearly in time from their values `before` one step of length Δt_prev back
  /// (r = Δt/Δt_prev); the ramp's predictor of the multipliers (problems/sliding.cpp).
  void extrapolate_normal_multipliers(const std::vector<double>& before, double r);

  // Per slave control point, last evaluation.
  const std::vector<double>& pressure() const { return pressure_; }
  const std::vector<double>& traction() const { return traction_; }
  const std::vector<double>& normalized_gap() const { return gap_; }    ///< g̃_A/w_A⁰
  const std::vector<double>& normalized_slip() const { return slip_; }  ///< s̃_A/w_A⁰
  const std::vector<double>& weight0() const { return weight0_; }
  /// \brief Restore the reference weights w_A⁰ of a checkpoint (they come from the run's first
  /// evaluation, so a restarted run must not take them from its own).
  void set_weight0(const std::vector<double>& w) { weight0_ = w; }
  const std::vector<int>& state() const { return state_; }  ///< 0 open, 1 stick, 2 slip

  // Totals over the slave period, last evaluation.
  double normal_force() const;      ///< Σ p_A w_A⁰
  double tangential_force() const;  ///< Σ t_A w_A⁰
  double contact_length() const;    ///< Σ_{A active} w_A⁰
  double max_penetration() const;   ///< max(0, max_A −g̃_A/w_A⁰)
  /// \brief Σ_A t_A Δs̃ᵖ_A / Δt of the last committed step: the frictional dissipation 𝓕 (2.10)
  /// integrated over the slave period (Δs̃ᵖ = s̃ less the elastic slip change w⁰Δt_A/ε_T of the
  /// penalty regularization; the augmented Lagrangian has none).
  double friction_power() const { return friction_power_; }
  /// \brief The same per slave control point (its share t_A Δs̃ᵖ_A/Δt; they sum to the total).
  const std::vector<double>& friction_power_nodes() const { return friction_power_nodes_; }
  int num_segments() const { return num_segments_; }
  /// ε_N and ε_T in effect: the scene's values times the penalty factor.
  double eps_n() const { return opt_.penalty * penalty_factor_; }
  double eps_t() const {
    return (opt_.tangential_penalty > 0 ? opt_.tangential_penalty : opt_.penalty) * penalty_factor_;
  }
  /// \brief Augmented Lagrangian: scale ε_N and ε_T by f ≥ 1 (the multipliers are kept; the
  /// converged state satisfies the constraints to the tolerance whatever the penalty).
  void set_penalty_factor(double f) { penalty_factor_ = f; }
  double penalty_factor() const { return penalty_factor_; }
  /// \brief The edge tangent (solvers::NonlinearProblem::set_edge_tangent): open points within
  /// the tolerance of touching (λ − ε_N g̃/w⁰ > −ε_N tolerance) enter the tangent as touching,
  /// without force, and so do the open points that the last evaluation with the tangent found
  /// touching (switched on after a failed line search: the rejected full Newton step, which
  /// pressed points that the open branch's tangent does not hold ε_N deep into the master);
  /// the residual is unchanged.
  void set_edge_tangent(bool on);
  /// \brief The slip-reversal step (solvers::NonlinearProblem::begin_line_search and
  /// reversal_fraction): the states and trial tractions τ of the last evaluation with the
  /// tangent (the line search's origin) are kept; after a trial evaluation, the smallest
  /// τ₀/(τ₀ − τ₁) over the points that slip at both with τ₀ τ₁ < 0: the fraction of the trial
  /// step at which τ, linear along it, is zero, in the middle of the stick range |τ| ≤ k₀ p
  /// (0 where no point reversed). On the slip branch the tangent has no tangential stiffness
  /// (∂t = k₀ sign τ ∂p), so Newton's step from one slip direction overshoots the stick range,
  /// 2 k₀ p/ε_T wide in the slip, into the other; the default scene's ramp took 148 Newton
  /// iterations and 383 evaluations with such reversals, most of them halvings.
  void begin_line_search() { line_search_origin_ = at_last_tangent_; }
  double reversal_fraction() const;

  /// Weighted gaps g̃, slips s̃, weights w (order 0), their gradients G, S over the face dofs
  /// (row-major per slave control point, order ≥ 1) and the Hessian part
  /// Σ_A (cg_A ∂²g̃_A + cs_A ∂²s̃_A) summed straight into the dense face block K (order 2).
  struct Evaluation {
    int n = 0;
    bool slip = false;
    std::vector<double> g, s, w, G, S, K;
    std::vector<double> cg, cs;
    /// Order ≥ 1: if not empty, only points in the support of control points with active[A]
    /// are integrated (the gradient rows of the others are left zero).
    std::vector<char> active;
  };
  /// \brief Weighted gaps, slips and weights at face displacements fu (order 0), their
  /// gradients (order ≥ 1) and the Hessian term Σ_A (cg_A ∂²g̃_A + cs_A ∂²s̃_A) (order 2).
  void evaluate(const std::vector<double>& fu, int order, Evaluation& ev) const;

  /// \brief The mortar matrices of the slave face at face displacements fu (segments, Gauss
  /// points and closest points exactly as the mechanical evaluation): per slave control points
  /// A, B and master control point C,
  ///   D_AB = ∫ N_A N_B dγ,  M_AC = ∫ N_A N̂_C(ξ(x)) dγ   (current slave arc length dγ),
  /// so that the weighted jump of a field θ is Σ_B D_AB θ_B − Σ_C M_AC θ̂_C and w_A = Σ_B D_AB
  /// (B-splines are a partition of unity; so Σ_C M_AC = w_A too: exact conservation).
  struct MortarMatrices {
    int ns = 0, nm = 0;
    std::vector<double> D, M;  ///< row-major ns × ns and ns × nm
  };
  MortarMatrices mortar_matrices(const Vector& u) const;
  MortarMatrices mortar_matrices(const std::vector<double>& fu) const;

  /// \brief One mortar integration point of the slave face at u (segments, Gauss points and
  /// closest points exactly as the mechanical evaluation), for the thermal contact integrated
  /// within elements: the slave functions of its span (column index of the slave's face control
  /// point, its reference abscissa unwrapped, value and η-derivative), the master functions at
  /// its closest point, the current arc-length weight dγ and the pointwise normal gap g_N
  /// (x_s − x_m)·n_m (> 0 open).
  struct InterfacePoint {
    int ns = 0, nm = 0;
    int slave_cp[5], master_cp[5];
    double slave_x[5], Ns[5], dNs[5], Nm[5];
    double dgamma = 0.0, gap = 0.0;
  };
  /// \param fu the face values at u (face_values), as mortar_matrices(fu) takes them
  std::vector<InterfacePoint> interface_points(const std::vector<double>& fu) const;

 private:
  double penalty_factor_ = 1.0;
  bool edge_tangent_ = false;
  /// Per slave point, an evaluation's contact states and trial tractions τ.
  struct PointStates {
    std::vector<int> state;
    std::vector<double> trial;
  };
  PointStates at_last_tangent_;     // the last evaluation with the tangent
  PointStates line_search_origin_;  // at_last_tangent_ when the line search began
  std::vector<char> edge_points_;   // the edge tangent's touching open points
  /// normal_force of the face displacements fu.
  double shifted_force(const std::vector<double>& fu, double delta);
  /// face_block's first pass: the point law at the weighted gaps and slips of ev (order 0) into
  /// the contact states and ev's residual weights cg, cs; returns the slip signs.
  std::vector<double> apply_point_law(Evaluation& ev);
  /// The master-knot crossings of the step start's configuration (fixed within a step:
  /// computed once, kept in cache_ until begin_step).
  std::vector<double> step_start_cuts(const SurfaceCurve& slave_old,
                                      const SurfaceCurve& master_old) const;
  /// The mortar segments' integration points at the face displacements fu (host).
  std::vector<detail::MortarPoint> prepare_points(const std::vector<double>& fu, bool slip,
                                                  int& num_segments) const;
  /// A point's control points, their face dofs and span knots (prepare_points).
  void point_locals(const std::vector<double>& fu, int slave_span, detail::MortarPoint& pd) const;
  /// prepare_points, reusing the last result for the same face displacements (the two passes of
  /// one evaluation see the same segments and closest points).
  const std::vector<detail::MortarPoint>& points(const std::vector<double>& fu, bool slip,
                                                 int& num_segments) const;
  struct PointCache;
  mutable std::shared_ptr<PointCache> cache_;

  const assembly::Discretization& disc_;
  ContactOptions opt_;
  std::vector<GO> dofs_;
  Teuchos::RCP<const Map> face_map_;
  Teuchos::RCP<const Import> import_;
  std::vector<double> fu_old_;  // face displacements at the start of the step
  std::vector<double> lambda_, lambda_t_, traction_old_;
  std::vector<double> weight0_, pressure_, traction_, gap_, slip_, trial_;
  std::vector<int> state_;
  double friction_power_ = 0.0;
  std::vector<double> friction_power_nodes_;
  int num_segments_ = 0;
};

}  // namespace slipscale::contact
