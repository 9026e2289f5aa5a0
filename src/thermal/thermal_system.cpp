#include "thermal/thermal_system.hpp"

#include <Teuchos_CommHelpers.hpp>

#include "assembly/fe_graph.hpp"
#include "basis/degree_dispatch.hpp"
#include "element/conduction.hpp"
#include "util/timers.hpp"

namespace slipscale::thermal {

using Teuchos::rcp;

ThermalSystem::ThermalSystem(const assembly::FESystem& mech, const std::vector<GO>& coupled)
    : mech_(mech) {
  const auto& quad = mech.quadrature();
  fe_ = assembly::build_fe_graph(mech.discretization(), quad, 1, {coupled}, mech.comm(),
                                 "ThermalSystem");
  // The displacement rows of every element node in the mechanical overlap map (the conduction
  // kernel evaluates the frozen deformed configuration).
  auto mech_overlap = mech.overlap_map();
  for (const auto& q : quad) {
    const int nb = q.num_basis;
    Kokkos::View<LO**> dl("slipscale::thermal::disp_lids", q.num_elements(), 2 * nb);
    auto dh = Kokkos::create_mirror_view(dl);
    auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.nodes);
    for (int l = 0; l < q.num_elements(); ++l)
      for (int A = 0; A < nb; ++A)
        for (int i = 0; i < 2; ++i)
          dh(l, 2 * A + i) = mech_overlap->getLocalElement(2 * GO(nodes(l, A)) + i);
    Kokkos::deep_copy(dl, dh);
    disp_lids_.push_back(dl);
  }
  u_overlap_ = rcp(new Vector(mech_overlap));
  t_overlap_ = rcp(new Vector(fe_.overlap_map));
  r_overlap_ = rcp(new Vector(fe_.overlap_map));
  importer_ = rcp(new Import(fe_.owned_map, fe_.overlap_map));
  exporter_ = rcp(new Export(fe_.overlap_map, fe_.owned_map));
}

namespace {

/// The conduction matrix of one body, one colour group of elements after another (plain adds:
/// the elements of a group share no row, and every entry sums its elements in one order
/// whatever the thread count); returns the body's current area.
template <int P>
double launch_conduction(const assembly::BodyQuadrature& q, double k, double c0_dt,
                         const assembly::ElementColours& colours, Kokkos::View<LO**> dl,
                         const assembly::ValueRuns& runs,
                         typename Vector::dual_view_type::t_dev::const_type u,
                         typename CrsMatrix::local_matrix_device_type K) {
  constexpr int NB = (P + 1) * (P + 1);
  const auto N = q.N;
  const auto dNdX = q.dNdX;
  const auto weight = q.weight;
  const int nq = q.points;
  const auto grouped = colours.elements;
  double area = 0.0;
  for (int c = 0; c < colours.groups(); ++c) {
    double group_area = 0.0;
    Kokkos::parallel_reduce(
        "slipscale::thermal::conduction",
        Kokkos::RangePolicy<ExecSpace>(colours.start[c], colours.start[c + 1]),
        KOKKOS_LAMBDA(const int i, double& sum) {
          const int l = grouped(i);
          double ue[NB][2];
          for (int a = 0; a < 2 * NB; ++a) ue[a / 2][a % 2] = u(dl(l, a), 0);
          double Ke[NB * NB];
          for (int k2 = 0; k2 < NB * NB; ++k2) Ke[k2] = 0.0;
          element::MechanicsPoint<NB> pt;
          for (int iq = 0; iq < nq; ++iq) {
            element::load_point<NB>(N, dNdX, weight, l, iq, pt);
            double F[2][2];
            element::deformation_gradient<NB>(pt, ue, F);
            sum += pt.weight * element::conduction_point<NB>(pt, F, k, c0_dt, Ke);
          }
          runs.scatter(l, K.values, Ke);
        },
        group_area);
    area += group_area;
  }
  return area;
}

}  // namespace

std::vector<double> ThermalSystem::assemble(const Vector& u, const std::vector<double>& k,
                                            const std::vector<double>& c0_dt) {
  util::ScopedTimer timer(util::Phase::thermal_assembly);
  const auto& quad = mech_.quadrature();
  TEUCHOS_TEST_FOR_EXCEPTION(k.size() != quad.size() || c0_dt.size() != quad.size(),
                             std::invalid_argument,
                             "ThermalSystem::assemble: one conductivity and capacity per body");
  mech_.to_overlap(u, *u_overlap_);
  fe_.matrix->beginAssembly();
  fe_.matrix->setAllToScalar(0.0);
  std::vector<double> local(quad.size()), area(quad.size());
  {
    auto uv = u_overlap_->getLocalViewDevice(Tpetra::Access::ReadOnly);
    auto K = fe_.matrix->getLocalMatrixDevice();
    for (size_t b = 0; b < quad.size(); ++b)
      basis::with_degree(quad[b].degree, [&](auto p) {
        local[b] = launch_conduction<decltype(p)::value>(quad[b], k[b], c0_dt[b], fe_.colours[b],
                                                         disp_lids_[b], fe_.value_runs[b], uv, K);
      });
  }
  fe_.matrix->endAssembly();
  Teuchos::reduceAll(*mech_.comm(), Teuchos::REDUCE_SUM, static_cast<int>(local.size()),
                     local.data(), area.data());
  return area;
}

void ThermalSystem::add_block(const std::vector<GO>& nodes, const std::vector<double>& K) {
  const size_t n = nodes.size();
  std::vector<LO> cols(n);
  auto colmap = fe_.matrix->getColMap();
  for (size_t b = 0; b < n; ++b) cols[b] = colmap->getLocalElement(nodes[b]);
  fe_.matrix->beginModify();
  {
    auto local = fe_.matrix->getLocalMatrixHost();
    for (size_t a = 0; a < n; ++a) {
      const LO l = fe_.owned_map->getLocalElement(nodes[a]);
      if (l == Teuchos::OrdinalTraits<LO>::invalid()) continue;
      const LO added = local.sumIntoValues(l, cols.data(), static_cast<LO>(n), &K[a * n]);
      TEUCHOS_TEST_FOR_EXCEPTION(added != static_cast<LO>(n), std::logic_error,
                                 "ThermalSystem::add_block: entries missing from the graph");
    }
  }
  fe_.matrix->endModify();
}

void ThermalSystem::load(const Vector& theta_old, const std::vector<double>& c0_dt,
                         const std::vector<Kokkos::View<double**>>& source, Vector& r) {
  util::ScopedTimer timer(util::Phase::thermal_assembly);
  t_overlap_->doImport(theta_old, *importer_, Tpetra::INSERT);
  r_overlap_->putScalar(0.0);
  {
    auto tv = t_overlap_->getLocalViewDevice(Tpetra::Access::ReadOnly);
    auto rv = r_overlap_->getLocalViewDevice(Tpetra::Access::ReadWrite);
    const auto& quad = mech_.quadrature();
    for (size_t b = 0; b < quad.size(); ++b) {
      const auto& q = quad[b];
      const auto N = q.N;
      const auto weight = q.weight;
      const auto nl = fe_.row_lids[b];
      const int nb = q.num_basis, nq = q.points;
      const double c = c0_dt[b];
      const auto s = b < source.size() ? source[b] : Kokkos::View<double**>();
      const bool has_source = s.extent(0) > 0;
      const auto& colours = fe_.colours[b];
      const auto grouped = colours.elements;
      for (int g = 0; g < colours.groups(); ++g)
        Kokkos::parallel_for(
            "slipscale::thermal::load",
            Kokkos::RangePolicy<ExecSpace>(colours.start[g], colours.start[g + 1]),
            KOKKOS_LAMBDA(const int i) {
              const int l = grouped(i);
              for (int iq = 0; iq < nq; ++iq) {
                double th = 0.0;
                for (int A = 0; A < nb; ++A) th += N(l, iq, A) * tv(nl(l, A), 0);
                const double f = weight(l, iq) * (c * th + (has_source ? s(l, iq) : 0.0));
                for (int A = 0; A < nb; ++A) rv(nl(l, A), 0) += N(l, iq, A) * f;
              }
            });
    }
    Kokkos::fence();
  }
  r.putScalar(0.0);
  r.doExport(*r_overlap_, *exporter_, Tpetra::ADD);
}

Kokkos::View<double**> ThermalSystem::point_values(const Vector& theta, int b) {
  t_overlap_->doImport(theta, *importer_, Tpetra::INSERT);
  const auto& q = mech_.quadrature()[b];
  Kokkos::View<double**> out("slipscale::thermal::point_theta", q.num_elements(), q.points);
  auto tv = t_overlap_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  const auto N = q.N;
  const auto nl = fe_.row_lids[b];
  const int nb = q.num_basis, nq = q.points;
  Kokkos::parallel_for(
      "slipscale::thermal::point_values", Kokkos::RangePolicy<ExecSpace>(0, q.num_elements()),
      KOKKOS_LAMBDA(const int l) {
        for (int iq = 0; iq < nq; ++iq) {
          double th = 0.0;
          for (int A = 0; A < nb; ++A) th += N(l, iq, A) * tv(nl(l, A), 0);
          out(l, iq) = th;
        }
      });
  Kokkos::fence();
  return out;
}

std::vector<double> ThermalSystem::body_means(const Vector& theta) {
  const auto& quad = mech_.quadrature();
  std::vector<double> local(2 * quad.size()), global(2 * quad.size()), mean(quad.size());
  for (size_t b = 0; b < quad.size(); ++b) {
    const auto pv = point_values(theta, static_cast<int>(b));
    const auto weight = quad[b].weight;
    const int nq = quad[b].points;
    double wt = 0.0, w = 0.0;
    Kokkos::parallel_reduce(
        "slipscale::thermal::body_mean", Kokkos::RangePolicy<ExecSpace>(0, quad[b].num_elements()),
        KOKKOS_LAMBDA(const int l, double& a) {
          for (int iq = 0; iq < nq; ++iq) a += weight(l, iq) * pv(l, iq);
        },
        wt);
    Kokkos::parallel_reduce(
        "slipscale::thermal::body_volume",
        Kokkos::RangePolicy<ExecSpace>(0, quad[b].num_elements()),
        KOKKOS_LAMBDA(const int l, double& a) {
          for (int iq = 0; iq < nq; ++iq) a += weight(l, iq);
        },
        w);
    local[2 * b] = wt;
    local[2 * b + 1] = w;
  }
  Teuchos::reduceAll(*mech_.comm(), Teuchos::REDUCE_SUM, static_cast<int>(local.size()),
                     local.data(), global.data());
  for (size_t b = 0; b < quad.size(); ++b) mean[b] = global[2 * b] / global[2 * b + 1];
  return mean;
}

}  // namespace slipscale::thermal
