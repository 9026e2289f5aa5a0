#pragma once
/// \file mechanics_problem.hpp
/// \brief Quasi-static finite-strain mechanics of all bodies: internal forces, dead loads and
/// prescribed displacements, as a NonlinearProblem for Newton.

#include <functional>
#include <string>
#include <vector>

#include "assembly/fe_system.hpp"
#include "geometry/face.hpp"
#include "solvers/newton.hpp"

namespace slipscale::assembly {

/// \brief R(u) = f_int(u) − f_ext with prescribed dofs eliminated (row and column of the tangent
/// replaced by the identity; their residual entries are zero). Prescribed values are written
/// into u by apply_dirichlet before a solve, so Newton increments vanish there.
class MechanicsProblem : public solvers::NonlinearProblem {
 public:
  MechanicsProblem(FESystem& system, std::vector<BodyMaterial> materials);

  FESystem& system() { return sys_; }
  const std::vector<BodyMaterial>& materials() const { return materials_; }
  /// \brief Length of the time step that the next residual evaluations integrate over.
  void set_time_step(double dt) { dt_ = dt; }
  double time_step() const { return dt_; }
  /// \brief Terms added to the residual (and tangent) after the bulk assembly and before the
  /// prescribed dofs are eliminated, e.g. contact: f(u, R, with_matrix).
  void set_extra_terms(std::function<void(const Vector&, Vector&, bool)> f) {
    extra_terms_ = std::move(f);
  }
  /// \brief What the extra terms' non-smooth law tells Newton (NonlinearProblem's optional
  /// members), e.g. MortarContact's edge tangent and slip reversals; each may be left empty.
  struct NonsmoothHooks {
    std::function<void(bool)> edge_tangent;     ///< set_edge_tangent
    std::function<void()> begin_line_search;    ///< begin_line_search
    std::function<double()> reversal_fraction;  ///< reversal_fraction
    std::function<bool()> admissible;           ///< admissible
  };
  void set_nonsmooth_hooks(NonsmoothHooks h) { hooks_ = std::move(h); }
  bool set_edge_tangent(bool on) override {
    if (!hooks_.edge_tangent) return false;
    hooks_.edge_tangent(on);
    return true;
  }
  void begin_line_search() override {
    if (hooks_.begin_line_search) hooks_.begin_line_search();
  }
  double reversal_fraction() const override {
    return hooks_.reversal_fraction ? hooks_.reversal_fraction() : 0.0;
  }
  bool admissible() const override { return !hooks_.admissible || hooks_.admissible(); }
  /// \brief Accept the converged step (material state and displacement).
  void commit(const Vector& u) { sys_.commit(u); }

  /// \brief Remove all prescribed dofs.
  void clear_dirichlet();
  /// \brief Prescribe component `comp` of every control point on a face of body b to `value`
  /// (a function of the control point's representative coordinates).
  template <class F>
  void prescribe_face(int b, geometry::Face face, int comp, F value);
  /// \brief Prescribe one global dof (only owned dofs are recorded).
  void prescribe(GO dof, double value);
  /// \brief Write the prescribed values into u.
  void apply_dirichlet(Vector& u) const;
  /// \brief Set the external force vector (owned).
  void set_external_force(const Vector& f) { f_ext_->assign(f); }
  /// \brief Three rigid-body modes (x, y translation, in-plane rotation), owned dof map.
  Teuchos::RCP<MultiVector> rigid_body_modes() const;
  /// \brief Representative nodal coordinates on the owned node map (for MueLu).
  Teuchos::RCP<MultiVector> node_coordinates() const;

  bool residual(const Vector& u, Vector& R) override;
  bool residual_and_jacobian(const Vector& u, Vector& R, Teuchos::RCP<CrsMatrix>& K) override;

  /// \brief Why the last residual could not be evaluated (empty if it could).
  const std::string& last_failure() const { return last_failure_; }
  /// \brief R(u) = f_int + contact − f_ext without eliminating the prescribed rows: at a
  /// converged state its entries at prescribed dofs are the reaction forces there. Without the
  /// extra terms (e.g. to leave a contact's state as the converged solve left it: its forces act
  /// on face dofs only, so the reactions of a face away from the contact are the same).
  bool unreduced_residual(const Vector& u, Vector& R, bool with_extra_terms = true);
  /// \brief The same without the extra terms, taken from the last evaluation when it was at
  /// exactly this u (Newton's converged iterate: no second assembly; the material trial states
  /// and integrals are then already those of u), else assembled.
  bool bulk_residual(const Vector& u, Vector& R);

 private:
  bool extra(const Vector& u, Vector& R, bool with_matrix);
  void remember_bulk(const Vector& u, const Vector& R);
  Teuchos::RCP<Vector> last_u_, last_bulk_;  // the last evaluation's u and R_bulk − f_ext
  /// The bulk residual and tangent of the last evaluation with one (values of the owned matrix
  /// before the extra terms and the elimination), its time step and the system's generation
  /// after it.
  struct BulkTangent {
    Teuchos::RCP<Vector> R;  // its u is last_u_ while the generation holds
    Kokkos::View<double*> values;
    double dt = 0.0;
    unsigned long generation = 0;
    bool valid = false;
  } bulk_tangent_;
  bool reuse_bulk_tangent(const Vector& u, Vector& R);
  void save_bulk_tangent(const Vector& R);
  void eliminate_rows(Vector& R) const;
  void eliminate_in_matrix();
  FESystem& sys_;
  std::vector<BodyMaterial> materials_;
  double dt_ = 1.0;
  std::function<void(const Vector&, Vector&, bool)> extra_terms_;
  NonsmoothHooks hooks_;
  std::string last_failure_;
  Teuchos::RCP<Vector> mask_, values_, f_ext_;
  mutable Teuchos::RCP<Vector> keep_;  // 1 − mask, rebuilt when the prescribed set changes
  mutable bool keep_dirty_ = true;
  Teuchos::RCP<const Import> col_importer_;
  Teuchos::RCP<Vector> col_mask_;
};

template <class F>
void MechanicsProblem::prescribe_face(int b, geometry::Face face, int comp, F value) {
  const auto& d = sys_.discretization();
  const geometry::Patch& p = d.body(b);
  for (int i = 0; i < p.num_cp_x(); ++i) {
    const int cp = p.face_cp(face, i);
    const auto X = p.cp_coordinates(cp);
    prescribe(2 * GO(d.node(b, cp)) + comp, value(X[0], X[1]));
  }
}

}  // namespace slipscale::assembly
