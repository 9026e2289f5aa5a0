#include "assembly/body_quadrature.hpp"

#include <stdexcept>

#include "basis/bspline.hpp"
#include "basis/degree_dispatch.hpp"
#include "basis/quadrature.hpp"

namespace slipscale::assembly {

BodyQuadrature build_body_quadrature(const Discretization& d, int b, int ppd) {
  const geometry::Patch& p = d.body(b);
  const int P = p.degree(), n1 = P + 1;
  if (ppd == 0) ppd = P + 1;
  if (ppd < 1 || ppd > basis::max_gauss_points)
    throw std::invalid_argument("build_body_quadrature: points per direction out of 1..8");
  BodyQuadrature q;
  q.body = b;
  q.degree = P;
  q.num_basis = n1 * n1;
  q.points = ppd * ppd;
  std::vector<int> mine;
  for (int e : d.my_elements()) {
    int be, ex, ey;
    d.element_location(e, be, ex, ey);
    if (be == b) mine.push_back(e);
  }
  const int ne = static_cast<int>(mine.size());
  q.elements = Kokkos::View<int*>("slipscale::quadrature::elements", ne);
  q.nodes = Kokkos::View<int**>("slipscale::quadrature::nodes", ne, q.num_basis);
  q.N = Kokkos::View<double***>("slipscale::quadrature::N", ne, q.points, q.num_basis);
  q.dNdX = Kokkos::View<double****>("slipscale::quadrature::dNdX", ne, q.points, q.num_basis, 2);
  q.weight = Kokkos::View<double**>("slipscale::quadrature::weight", ne, q.points);
  q.X = Kokkos::View<double***>("slipscale::quadrature::X", ne, q.points, 2);
  auto elements = Kokkos::create_mirror_view(q.elements);
  auto nodes = Kokkos::create_mirror_view(q.nodes);
  auto N = Kokkos::create_mirror_view(q.N);
  auto dNdX = Kokkos::create_mirror_view(q.dNdX);
  auto weight = Kokkos::create_mirror_view(q.weight);
  auto X = Kokkos::create_mirror_view(q.X);
  std::vector<int> en(q.num_basis);
  for (int l = 0; l < ne; ++l) {
    const int e = mine[l];
    int be, ex, ey;
    d.element_location(e, be, ex, ey);
    elements(l) = e;
    d.element_nodes(e, en.data());
    for (int A = 0; A < q.num_basis; ++A) nodes(l, A) = en[A];
    std::vector<int> cps(q.num_basis);
    p.element_control_points(ex, ey, cps.data());
    std::vector<double> Yc(q.num_basis);
    for (int A = 0; A < q.num_basis; ++A) Yc[A] = p.cp_y(cps[A]);
    for (int qy = 0; qy < ppd; ++qy)
      for (int qx = 0; qx < ppd; ++qx) {
        double sx, wx, sy, wy;
        basis::gauss_legendre(ppd, qx, sx, wx);
        basis::gauss_legendre(ppd, qy, sy, wy);
        const double hx = p.kx().span_width(), hy = p.ky().span_width();
        const double xi = p.kx().span_begin(ex) + sx * hx;
        const double eta = p.ky().span_begin(ey) + sy * hy;
        double Nx[5], dNx[5], Ny[5], dNy[5], Nt[25], dxi[25], deta[25];
        basis::with_degree(P, [&](auto pc) {
          constexpr int PP = decltype(pc)::value;
          basis::BSpline<PP>::eval(p.kx().span_knots(ex), xi, Nx, dNx);
          basis::BSpline<PP>::eval(p.ky().span_knots(ey), eta, Ny, dNy);
          basis::TensorBasis<PP>::eval(Nx, dNx, Ny, dNy, Nt, dxi, deta);
        });
        // Map x = ξ, y = Σ N_A Y_A: J = [[1, 0], [y_ξ, y_η]], det J = y_η.
        double y = 0, y_xi = 0, y_eta = 0;
        for (int A = 0; A < q.num_basis; ++A) {
          y += Nt[A] * Yc[A];
          y_xi += dxi[A] * Yc[A];
          y_eta += deta[A] * Yc[A];
        }
        if (!(y_eta > 0.0))
          throw std::runtime_error("build_body_quadrature: non-positive Jacobian in body " +
                                   std::to_string(b));
        const int iq = qx + ppd * qy;
        for (int A = 0; A < q.num_basis; ++A) {
          // ∂N/∂y = N_η / y_η; ∂N/∂x = N_ξ − ∂N/∂y · y_ξ.
          const double dy = deta[A] / y_eta;
          N(l, iq, A) = Nt[A];
          dNdX(l, iq, A, 0) = dxi[A] - dy * y_xi;
          dNdX(l, iq, A, 1) = dy;
        }
        weight(l, iq) = wx * wy * hx * hy * y_eta;
        X(l, iq, 0) = xi;
        X(l, iq, 1) = y;
      }
  }
  Kokkos::deep_copy(q.elements, elements);
  Kokkos::deep_copy(q.nodes, nodes);
  Kokkos::deep_copy(q.N, N);
  Kokkos::deep_copy(q.dNdX, dNdX);
  Kokkos::deep_copy(q.weight, weight);
  Kokkos::deep_copy(q.X, X);
  return q;
}

void set_body_force(BodyQuadrature& q, const std::function<void(double, double, double*)>& f) {
  q.body_force =
      Kokkos::View<double***>("slipscale::quadrature::body_force", q.num_elements(), q.points, 2);
  auto bf = Kokkos::create_mirror_view(q.body_force);
  auto X = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.X);
  for (int l = 0; l < q.num_elements(); ++l)
    for (int iq = 0; iq < q.points; ++iq) f(X(l, iq, 0), X(l, iq, 1), &bf(l, iq, 0));
  Kokkos::deep_copy(q.body_force, bf);
}

}  // namespace slipscale::assembly
