#include "assembly/mechanics_problem.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <cmath>
#include <stdexcept>

namespace slipscale::assembly {

using Teuchos::RCP;
using Teuchos::rcp;

MechanicsProblem::MechanicsProblem(FESystem& system, std::vector<BodyMaterial> materials)
    : sys_(system), materials_(std::move(materials)) {
  mask_ = rcp(new Vector(sys_.owned_map()));
  values_ = rcp(new Vector(sys_.owned_map()));
  f_ext_ = rcp(new Vector(sys_.owned_map()));
}

void MechanicsProblem::clear_dirichlet() {
  keep_dirty_ = true;
  mask_->putScalar(0.0);
  values_->putScalar(0.0);
}

void MechanicsProblem::prescribe(GO dof, double value) {
  const LO l = sys_.owned_map()->getLocalElement(dof);
  if (l == Teuchos::OrdinalTraits<LO>::invalid()) return;
  keep_dirty_ = true;
  mask_->replaceLocalValue(l, 1.0);
  values_->replaceLocalValue(l, value);
}

void MechanicsProblem::apply_dirichlet(Vector& u) const {
  auto uh = u.getLocalViewHost(Tpetra::Access::ReadWrite);
  auto mh = mask_->getLocalViewHost(Tpetra::Access::ReadOnly);
  auto vh = values_->getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < uh.extent(0); ++i)
    if (mh(i, 0) != 0.0) uh(i, 0) = vh(i, 0);
}

void MechanicsProblem::eliminate_rows(Vector& R) const {
  // R ← (1 − mask) ∘ R
  if (keep_dirty_) {
    keep_ = rcp(new Vector(R.getMap()));
    keep_->putScalar(1.0);
    keep_->update(-1.0, *mask_, 1.0);
    keep_dirty_ = false;
  }
  R.elementWiseMultiply(1.0, *keep_, R, 0.0);
}

bool MechanicsProblem::extra(const Vector& u, Vector& R, bool with_matrix) {
  if (!extra_terms_) return true;
  try {
    extra_terms_(u, R, with_matrix);
  } catch (const std::runtime_error& e) {
    last_failure_ = e.what();  // e.g. a contact projection that found no closest point
    return false;
  }
  return true;
}

void MechanicsProblem::remember_bulk(const Vector& u, const Vector& R) {
  if (last_u_.is_null()) {
    last_u_ = rcp(new Vector(u.getMap()));
    last_bulk_ = rcp(new Vector(R.getMap()));
  }
  last_u_->assign(u);
  last_bulk_->update(1.0, R, -1.0, *f_ext_, 0.0);
}

bool MechanicsProblem::bulk_residual(const Vector& u, Vector& R) {
  if (!last_u_.is_null()) {
    Vector d(u, Teuchos::Copy);
    d.update(-1.0, *last_u_, 1.0);
    if (d.normInf() == 0.0) {
      R.assign(*last_bulk_);
      return true;
    }
  }
  return unreduced_residual(u, R, false);
}

bool MechanicsProblem::residual(const Vector& u, Vector& R) {
  sys_.assemble_mechanics(materials_, dt_, u, R, false);
  remember_bulk(u, R);
  if (!extra(u, R, false)) return false;
  R.update(-1.0, *f_ext_, 1.0);
  eliminate_rows(R);
  return std::isfinite(R.norm2());
}

void MechanicsProblem::eliminate_in_matrix() {
  RCP<FECrsMatrix> K = sys_.matrix();
  if (col_importer_.is_null()) {
    col_importer_ = rcp(new Import(sys_.owned_map(), K->getColMap()));
    col_mask_ = rcp(new Vector(K->getColMap()));
  }
  col_mask_->doImport(*mask_, *col_importer_, Tpetra::INSERT);
  K->beginModify();
  {
    auto local = K->getLocalMatrixDevice();
    auto rowmap = K->getRowMap()->getLocalMap();
    auto colmap = K->getColMap()->getLocalMap();
    auto rmask = mask_->getLocalViewDevice(Tpetra::Access::ReadOnly);
    auto cmask = col_mask_->getLocalViewDevice(Tpetra::Access::ReadOnly);
    Kokkos::parallel_for(
        "slipscale::problems::eliminate_dirichlet",
        Kokkos::RangePolicy<ExecSpace>(0, local.numRows()), KOKKOS_LAMBDA(const LO r) {
          const LO diag = colmap.getLocalElement(rowmap.getGlobalElement(r));
          auto row = local.row(r);
          const bool fixed = rmask(r, 0) != 0.0;
          for (LO k = 0; k < row.length; ++k) {
            const LO c = row.colidx(k);
            if (fixed)
              row.value(k) = (c == diag) ? 1.0 : 0.0;
            else if (cmask(c, 0) != 0.0)
              row.value(k) = 0.0;
          }
        });
    Kokkos::fence();
  }
  K->endModify();
}

bool MechanicsProblem::reuse_bulk_tangent(const Vector& u, Vector& R) {
  if (!bulk_tangent_.valid || bulk_tangent_.generation != sys_.generation() ||
      bulk_tangent_.dt != dt_ || last_u_.is_null())
    return false;
  // No assembly since the saved one (same generation), so last_u_ is still its u.
  Vector d(u, Teuchos::Copy);
  d.update(-1.0, *last_u_, 1.0);
  if (d.normInf() != 0.0) return false;  // a collective decision: the same on every rank
  R.assign(*bulk_tangent_.R);
  RCP<FECrsMatrix> K = sys_.matrix();
  K->beginModify();
  Kokkos::deep_copy(K->getLocalMatrixDevice().values, bulk_tangent_.values);
  K->endModify();
  return true;
}

void MechanicsProblem::save_bulk_tangent(const Vector& R) {
  if (bulk_tangent_.R.is_null()) bulk_tangent_.R = rcp(new Vector(R.getMap()));
  bulk_tangent_.R->assign(R);
  auto values = sys_.matrix()->getLocalMatrixDevice().values;
  if (bulk_tangent_.values.extent(0) != values.extent(0))
    bulk_tangent_.values =
        Kokkos::View<double*>("slipscale::assembly::bulk_tangent", values.extent(0));
  Kokkos::deep_copy(bulk_tangent_.values, values);
  bulk_tangent_.dt = dt_;
  bulk_tangent_.generation = sys_.generation();
  bulk_tangent_.valid = true;
}

bool MechanicsProblem::residual_and_jacobian(const Vector& u, Vector& R, RCP<CrsMatrix>& K) {
  // The first evaluation of a solve after an augmented-Lagrangian update is at the previous
  // solve's converged u, where only the contact terms changed: the bulk part is reused.
  if (!reuse_bulk_tangent(u, R)) {
    sys_.assemble_mechanics(materials_, dt_, u, R, true);
    save_bulk_tangent(R);
  }
  remember_bulk(u, R);
  if (!extra(u, R, true)) return false;
  R.update(-1.0, *f_ext_, 1.0);
  eliminate_rows(R);
  eliminate_in_matrix();
  K = sys_.matrix();
  return std::isfinite(R.norm2());
}

RCP<MultiVector> MechanicsProblem::rigid_body_modes() const {
  auto modes = rcp(new MultiVector(sys_.owned_map(), 3));
  const auto& d = sys_.discretization();
  auto m = modes->getLocalViewHost(Tpetra::Access::OverwriteAll);
  const auto& owned = d.owned_dofs();
  for (size_t l = 0; l < owned.size(); ++l) {
    const int node = static_cast<int>(owned[l] / 2), c = static_cast<int>(owned[l] % 2);
    int b, cp;
    d.node_location(node, b, cp);
    const auto X = d.body(b).cp_coordinates(cp);
    m(l, 0) = c == 0 ? 1.0 : 0.0;
    m(l, 1) = c == 1 ? 1.0 : 0.0;
    m(l, 2) = c == 0 ? -X[1] : X[0];
  }
  return modes;
}

RCP<MultiVector> MechanicsProblem::node_coordinates() const {
  const auto& d = sys_.discretization();
  std::vector<GO> nodes;
  for (long long dof : d.owned_dofs())
    if (dof % 2 == 0) nodes.push_back(dof / 2);
  const Tpetra::global_size_t invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  auto map = rcp(new Map(invalid, nodes.data(), nodes.size(), 0, sys_.comm()));
  auto coords = rcp(new MultiVector(map, 2));
  auto c = coords->getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t l = 0; l < nodes.size(); ++l) {
    int b, cp;
    d.node_location(static_cast<int>(nodes[l]), b, cp);
    const auto X = d.body(b).cp_coordinates(cp);
    c(l, 0) = X[0];
    c(l, 1) = X[1];
  }
  return coords;
}

bool MechanicsProblem::unreduced_residual(const Vector& u, Vector& R, bool with_extra_terms) {
  sys_.assemble_mechanics(materials_, dt_, u, R, false);
  if (with_extra_terms && !extra(u, R, false)) return false;
  R.update(-1.0, *f_ext_, 1.0);
  return true;
}

}  // namespace slipscale::assembly
