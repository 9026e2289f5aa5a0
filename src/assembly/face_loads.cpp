#include "assembly/face_loads.hpp"

#include <Teuchos_CommHelpers.hpp>

#include "basis/quadrature.hpp"

namespace slipscale::assembly {

std::vector<double> face_weights(const geometry::Patch& p) {
  const int P = p.degree(), nq = P + 1;
  std::vector<double> integral(p.num_cp_x(), 0.0);
  double N[5], dN[5];
  for (int e = 0; e < p.nx(); ++e)
    for (int iq = 0; iq < nq; ++iq) {
      double s, w;
      basis::gauss_legendre(nq, iq, s, w);
      const double xi = p.kx().span_begin(e) + s * p.kx().span_width();
      geometry::evaluate_basis(p.kx(), xi, N, dN);
      for (int a = 0; a <= P; ++a)
        integral[p.kx().wrap(p.kx().first_basis(e) + a)] += w * p.kx().span_width() * N[a];
    }
  return integral;
}

Teuchos::RCP<Vector> face_traction(const FESystem& sys, int b, geometry::Face f, double tx,
                                   double ty) {
  auto v = Teuchos::rcp(new Vector(sys.owned_map()));
  const Discretization& d = sys.discretization();
  const std::vector<double> w = face_weights(d.body(b));
  const std::vector<long long> nodes = d.face_nodes(b, f);
  for (size_t i = 0; i < nodes.size(); ++i)
    for (int c = 0; c < 2; ++c) {
      const LO l = sys.owned_map()->getLocalElement(2 * GO(nodes[i]) + c);
      if (l != Teuchos::OrdinalTraits<LO>::invalid())
        v->sumIntoLocalValue(l, w[i] * (c == 0 ? tx : ty));
    }
  return v;
}

double face_sum(const Discretization& d, const Comm& comm, const Vector& v, int b, geometry::Face f,
                int comp, int dofs_per_node) {
  auto h = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  double local = 0.0;
  for (long long n : d.face_nodes(b, f)) {
    const LO l = v.getMap()->getLocalElement(dofs_per_node * GO(n) + comp);
    if (l != Teuchos::OrdinalTraits<LO>::invalid()) local += h(l, 0);
  }
  double global = 0.0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, local, Teuchos::outArg(global));
  return global;
}

}  // namespace slipscale::assembly
