#pragma once
// Test helper: one body, its FE system and mechanics problem, solved by Newton with KLU2.
#include <Teuchos_CommHelpers.hpp>
#include <memory>

#include "assembly/face_loads.hpp"
#include "assembly/mechanics_problem.hpp"

namespace slipscale::test_support {

struct SingleBody {
  std::unique_ptr<geometry::Patch> patch;
  std::unique_ptr<assembly::Discretization> disc;
  std::unique_ptr<assembly::FESystem> sys;
  std::unique_ptr<assembly::MechanicsProblem> prob;

  SingleBody(const geometry::Patch& p, const assembly::BodyMaterial& m,
             Teuchos::RCP<const Comm> comm) {
    patch.reset(new geometry::Patch(p));
    disc.reset(new assembly::Discretization({patch.get()}, comm->getSize(), comm->getRank()));
    sys.reset(new assembly::FESystem(*disc, comm));
    prob.reset(new assembly::MechanicsProblem(*sys, {m}));
  }

  /// Values of u at the quadrature points of q (same body), with the overlap import.
  std::vector<std::array<double, 2>> at_points(const assembly::BodyQuadrature& q, const Vector& u,
                                               std::vector<double>* dudx = nullptr) {
    Vector uo(sys->overlap_map());
    sys->to_overlap(u, uo);
    auto uv = uo.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto N = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.N);
    auto dN = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.dNdX);
    auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.nodes);
    std::vector<std::array<double, 2>> out;
    if (dudx) dudx->clear();
    for (int l = 0; l < q.num_elements(); ++l)
      for (int iq = 0; iq < q.points; ++iq) {
        std::array<double, 2> v{0.0, 0.0};
        double g[4] = {0, 0, 0, 0};
        for (int A = 0; A < q.num_basis; ++A)
          for (int i = 0; i < 2; ++i) {
            const double ua = uv(sys->overlap_map()->getLocalElement(2 * GO(nodes(l, A)) + i), 0);
            v[i] += N(l, iq, A) * ua;
            for (int J = 0; J < 2; ++J) g[2 * i + J] += dN(l, iq, A, J) * ua;
          }
        out.push_back(v);
        if (dudx) dudx->insert(dudx->end(), g, g + 4);
      }
    return out;
  }
};

}  // namespace slipscale::test_support
