#include "assembly/fe_system.hpp"

#include <optional>

#include <Teuchos_CommHelpers.hpp>

#include "assembly/fe_graph.hpp"
#include "basis/degree_dispatch.hpp"
#include "element/mechanics.hpp"
#include "util/timers.hpp"

namespace slipscale::assembly {

FESystem::FESystem(const Discretization& d, Teuchos::RCP<const Comm> comm, int ppd,
                   const std::vector<std::vector<GO>>& coupled_dofs)
    : disc_(d), comm_(comm) {
  using Teuchos::rcp;
  for (int b = 0; b < d.num_bodies(); ++b) quad_.push_back(build_body_quadrature(d, b, ppd));
  fe_ = build_fe_graph(d, quad_, 2, coupled_dofs, comm, "FESystem");
  importer_ = rcp(new Import(fe_.owned_map, fe_.overlap_map));
  exporter_ = rcp(new Export(fe_.overlap_map, fe_.owned_map));
  u_overlap_ = rcp(new Vector(fe_.overlap_map));
  r_overlap_ = rcp(new Vector(fe_.overlap_map));
  u_committed_overlap_ = rcp(new Vector(fe_.overlap_map));
  committed_.resize(quad_.size());
  trial_.resize(quad_.size());
  integrals_.resize(quad_.size());
  point_theta_.resize(quad_.size());
  for (const auto& q : quad_)
    point_dissipation_.push_back(
        Kokkos::View<double**>("slipscale::assembly::dissipation", q.num_elements(), q.points));
}

void FESystem::commit(const Vector& u) {
  ++generation_;
  to_overlap(u, *u_committed_overlap_);
  for (size_t b = 0; b < quad_.size(); ++b)
    if (trial_[b].extent(0) > 0) Kokkos::deep_copy(committed_[b], trial_[b]);
}

std::vector<double> FESystem::committed_values(int b) const {
  if (committed_[b].extent(0) == 0) return {};
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), committed_[b]);
  std::vector<double> v;
  v.reserve(h.size());
  for (size_t l = 0; l < h.extent(0); ++l)
    for (size_t q = 0; q < h.extent(1); ++q)
      for (size_t k = 0; k < h.extent(2); ++k) v.push_back(h(l, q, k));
  return v;
}

void FESystem::restore_committed(const Vector& u, const std::vector<std::vector<double>>& history,
                                 const std::vector<BodyMaterial>& materials) {
  ++generation_;
  to_overlap(u, *u_committed_overlap_);
  for (size_t b = 0; b < quad_.size(); ++b) {
    const size_t ns = materials[b].law.state_size();
    const size_t ne = quad_[b].num_elements(), nq = quad_[b].points;
    if (history[b].size() != ne * nq * ns)
      throw std::runtime_error("checkpoint: body " + std::to_string(b) + " history holds " +
                               std::to_string(history[b].size()) +
                               " values on this rank, the run " + std::to_string(ne * nq * ns));
    if (ns == 0) {
      committed_[b] = trial_[b] = Kokkos::View<double***>();
      continue;
    }
    committed_[b] = Kokkos::View<double***>("slipscale::assembly::state", ne, nq, ns);
    trial_[b] = Kokkos::View<double***>("slipscale::assembly::trial_state", ne, nq, ns);
    auto h = Kokkos::create_mirror_view(committed_[b]);
    size_t i = 0;
    for (size_t l = 0; l < ne; ++l)
      for (size_t q = 0; q < nq; ++q)
        for (size_t k = 0; k < ns; ++k) h(l, q, k) = history[b][i++];
    Kokkos::deep_copy(committed_[b], h);
  }
}

void FESystem::add_block(const std::vector<GO>& dofs, const std::vector<double>& R,
                         const std::vector<double>& K, Vector& Rv, bool with_matrix) {
  const size_t n = dofs.size();
  std::vector<LO> cols(n);
  if (with_matrix) {
    auto colmap = fe_.matrix->getColMap();
    for (size_t b = 0; b < n; ++b) cols[b] = colmap->getLocalElement(dofs[b]);
    fe_.matrix->beginModify();
  }
  {
    // The owned matrix is fill complete: sum into its local values (host).
    auto local = with_matrix ? fe_.matrix->getLocalMatrixHost()
                             : typename CrsMatrix::local_matrix_host_type();
    for (size_t a = 0; a < n; ++a) {
      const LO l = fe_.owned_map->getLocalElement(dofs[a]);
      if (l == Teuchos::OrdinalTraits<LO>::invalid()) continue;
      Rv.sumIntoLocalValue(l, R[a]);
      if (!with_matrix) continue;
      const LO added = local.sumIntoValues(l, cols.data(), static_cast<LO>(n), &K[a * n]);
      TEUCHOS_TEST_FOR_EXCEPTION(added != static_cast<LO>(n), std::logic_error,
                                 "FESystem::add_block: entries missing from the graph");
    }
  }
  if (with_matrix) fe_.matrix->endModify();
}

void FESystem::to_overlap(const Vector& owned, Vector& overlap) const {
  overlap.doImport(owned, *importer_, Tpetra::INSERT);
}

namespace {

/// Launch the mechanics kernel over one body's elements, one colour group after another:
/// gather, material update per point into the trial state, element residual/tangent, scatter
/// (plain adds: the elements of a group share no row), body integrals.
template <int P, bool Symmetric>
void launch_mechanics(const BodyQuadrature& q, const BodyMaterial& mat, double dt,
                      const ElementColours& colours, Kokkos::View<LO**> rl, const ValueRuns& runs,
                      typename Vector::dual_view_type::t_dev::const_type u,
                      typename Vector::dual_view_type::t_dev::const_type u_old,
                      typename Vector::dual_view_type::t_dev r,
                      typename CrsMatrix::local_matrix_device_type K,
                      Kokkos::View<double***> committed, Kokkos::View<double***> trial,
                      Kokkos::View<double* [5]> sums, Kokkos::View<double**> point_theta,
                      Kokkos::View<double**> dissipation, bool with_matrix) {
  using State = material::ThermoViscoelastic::State;
  constexpr int NB = (P + 1) * (P + 1);
  constexpr int nd = 2 * NB;
  const bool has_force = q.body_force.extent(0) > 0;
  const bool has_state = committed.extent(0) > 0;
  const auto N = q.N;
  const auto dNdX = q.dNdX;
  const auto weight = q.weight;
  const auto bf = q.body_force;
  const int nq = q.points;
  const material::ThermoViscoelastic law = mat.law;
  const double theta = mat.theta;
  const bool local_theta = point_theta.extent(0) > 0;
  const auto grouped = colours.elements;
  for (int c = 0; c < colours.groups(); ++c)
    Kokkos::parallel_for(
        "slipscale::assembly::mechanics",
        Kokkos::RangePolicy<ExecSpace>(colours.start[c], colours.start[c + 1]),
        KOKKOS_LAMBDA(const int i) {
          const int l = grouped(i);
          double ue[NB][2], uo[NB][2];
          for (int a = 0; a < nd; ++a) {
            ue[a / 2][a % 2] = u(rl(l, a), 0);
            uo[a / 2][a % 2] = u_old(rl(l, a), 0);
          }
          double Re[nd] = {};
          element::ElementMatrix<NB, Symmetric> Ke;
          if (with_matrix) Ke.zero();
          double acc[5] = {};
          element::MechanicsPoint<NB> pt;
          element::TangentPairs<NB, Symmetric> tangent;  // two points at a time
          for (int iq = 0; iq < nq; ++iq) {
            element::load_point<NB>(N, dNdX, weight, l, iq, pt);
            pt.body_force[0] = has_force ? bf(l, iq, 0) : 0.0;
            pt.body_force[1] = has_force ? bf(l, iq, 1) : 0.0;
            double F[2][2], Fo[2][2], c[3], co[3];
            element::deformation_gradient<NB>(pt, ue, F);
            element::deformation_gradient<NB>(pt, uo, Fo);
            material::right_cauchy_green(F, c);
            material::right_cauchy_green(Fo, co);
            State old, next;
            if (has_state) law.unpack_state(&committed(l, iq, 0), old);
            material::ThermoViscoelastic::Response mr;
            law.update(c, co, local_theta ? point_theta(l, iq) : theta, dt, old, next, mr,
                       with_matrix);
            dissipation(l, iq) = mr.viscous + mr.damage;
            if (has_state) law.pack_state(next, &trial(l, iq, 0));
            element::mechanics_residual<NB>(pt, F, mr.S, Re);
            if (with_matrix) tangent.add(pt, F, mr.S, mr.D, Ke);
            const double point_sums[5] = {mr.viscous, mr.damage, mr.heating_e, mr.heating_v,
                                          mr.psi};
            for (int k = 0; k < 5; ++k) acc[k] += pt.weight * point_sums[k];
          }
          for (int k = 0; k < 5; ++k) sums(l, k) = acc[k];
          for (int a = 0; a < nd; ++a) r(rl(l, a), 0) += Re[a];
          if (!with_matrix) return;
          tangent.flush(Ke);
          Ke.finish();
          runs.scatter(l, K.values, Ke.K);
        });
}

}  // namespace

void FESystem::assemble_mechanics(const std::vector<BodyMaterial>& materials, double dt,
                                  const Vector& u, Vector& R, bool with_matrix) {
  util::ScopedTimer timer(util::Phase::element_assembly);
  std::optional<util::ScopedTimer> residual_timer;
  if (!with_matrix) residual_timer.emplace(util::Phase::residual_assembly);
  ++generation_;
  TEUCHOS_TEST_FOR_EXCEPTION(static_cast<int>(materials.size()) != disc_.num_bodies(),
                             std::invalid_argument,
                             "FESystem::assemble_mechanics: one material per body required");
  TEUCHOS_TEST_FOR_EXCEPTION(!(dt > 0.0), std::invalid_argument,
                             "FESystem::assemble_mechanics: time step must be positive");
  for (size_t b = 0; b < quad_.size(); ++b) {
    const auto& law = materials[b].law;
    const size_t ns = law.state_size();
    if (ns > 0 && committed_[b].extent(2) != ns) {
      // First use: the reference state (identity C_v⁻¹, no damage) at every point.
      committed_[b] = Kokkos::View<double***>("slipscale::assembly::state", quad_[b].num_elements(),
                                              quad_[b].points, ns);
      trial_[b] = Kokkos::View<double***>("slipscale::assembly::trial_state",
                                          quad_[b].num_elements(), quad_[b].points, ns);
      auto h = Kokkos::create_mirror_view(committed_[b]);
      for (size_t l = 0; l < h.extent(0); ++l)
        for (size_t q = 0; q < h.extent(1); ++q)
          law.pack_state(material::ThermoViscoelastic::State{}, &h(l, q, 0));
      Kokkos::deep_copy(committed_[b], h);
    } else if (ns == 0) {
      committed_[b] = trial_[b] = Kokkos::View<double***>();
    }
  }
  to_overlap(u, *u_overlap_);
  r_overlap_->putScalar(0.0);
  if (with_matrix) {
    fe_.matrix->beginAssembly();
    fe_.matrix->setAllToScalar(0.0);
  }
  {
    auto uv = u_overlap_->getLocalViewDevice(Tpetra::Access::ReadOnly);
    auto uo = u_committed_overlap_->getLocalViewDevice(Tpetra::Access::ReadOnly);
    auto rv = r_overlap_->getLocalViewDevice(Tpetra::Access::ReadWrite);
    typename CrsMatrix::local_matrix_device_type K;
    if (with_matrix) K = fe_.matrix->getLocalMatrixDevice();
    for (size_t b = 0; b < quad_.size(); ++b) {
      // Per element, summed below in the colour order of the kernels: the same sums at every
      // thread count (and the Serial build's).
      Kokkos::View<double* [5]> sums(
          Kokkos::view_alloc(Kokkos::WithoutInitializing, "slipscale::assembly::integrals"),
          quad_[b].num_elements());  // every element writes its row
      basis::with_degree(quad_[b].degree, [&](auto p) {
        constexpr int P = decltype(p)::value;
        if (materials[b].law.symmetric_tangent())
          launch_mechanics<P, true>(quad_[b], materials[b], dt, fe_.colours[b], fe_.row_lids[b],
                                    fe_.value_runs[b], uv, uo, rv, K, committed_[b], trial_[b],
                                    sums, point_theta_[b], point_dissipation_[b], with_matrix);
        else
          launch_mechanics<P, false>(quad_[b], materials[b], dt, fe_.colours[b], fe_.row_lids[b],
                                     fe_.value_runs[b], uv, uo, rv, K, committed_[b], trial_[b],
                                     sums, point_theta_[b], point_dissipation_[b], with_matrix);
      });
      auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sums);
      auto order =
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fe_.colours[b].elements);
      double local[5] = {}, global[5];
      for (size_t i = 0; i < order.extent(0); ++i)
        for (int k = 0; k < 5; ++k) local[k] += h(order(i), k);
      Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, 5, local, global);
      integrals_[b] = {global[0], global[1], global[2], global[3], global[4]};
    }
  }
  if (with_matrix) fe_.matrix->endAssembly();
  R.putScalar(0.0);
  R.doExport(*r_overlap_, *exporter_, Tpetra::ADD);
}

}  // namespace slipscale::assembly
