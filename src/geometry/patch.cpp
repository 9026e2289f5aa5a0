#include "geometry/patch.hpp"

#include <Teuchos_SerialDenseMatrix.hpp>
#include <Teuchos_SerialDenseSolver.hpp>
#include <Teuchos_SerialDenseVector.hpp>
#include <stdexcept>

#include "basis/bspline.hpp"
#include "basis/degree_dispatch.hpp"

namespace slipscale::geometry {

int evaluate_basis(const KnotVector& kv, double t, double* N, double* dN) {
  const int e = kv.find_span(t);
  double tl = t;
  if (kv.periodic()) tl -= kv.extent() * std::floor(t / kv.extent());
  basis::with_degree(kv.degree(), [&](auto p) {
    basis::BSpline<decltype(p)::value>::eval(kv.span_knots(e), tl, N, dN);
  });
  return e;
}

Patch::Patch(int degree, int nx, int ny, double length, const FaceShape& bottom,
             const FaceShape& top)
    : kx_(degree, nx, length, true), ky_(degree, ny, 1.0, false) {
  const int n = num_cp_x();
  std::vector<double> zb(n), zt(n);
  for (int i = 0; i < n; ++i) {
    const double g = kx_.greville(i);
    zb[i] = bottom.offset + bottom.profile(g);
    zt[i] = top.offset + top.profile(g);
    if (!(zt[i] > zb[i]))
      throw std::invalid_argument("Patch: the top face must lie above the bottom face everywhere");
  }
  const std::vector<double> sb = interpolate_periodic(zb), st = interpolate_periodic(zt);
  y_.resize(num_control_points());
  for (int j = 0; j < num_cp_y(); ++j) {
    const double g = ky_.greville(j);  // 0 for j = 0, 1 for the last row
    for (int i = 0; i < n; ++i) y_[cp(i, j)] = sb[i] * (1.0 - g) + st[i] * g;
  }
}

std::vector<double> Patch::interpolate_periodic(const std::vector<double>& f) const {
  const int n = num_cp_x();
  const int P = degree();
  Teuchos::SerialDenseMatrix<int, double> A(n, n);
  Teuchos::SerialDenseVector<int, double> c(n), b(n);
  double N[5], dN[5];
  for (int k = 0; k < n; ++k) {
    const int e = evaluate_basis(kx_, kx_.greville(k), N, dN);
    for (int a = 0; a <= P; ++a) A(k, kx_.wrap(kx_.first_basis(e) + a)) += N[a];
    b(k) = f[k];
  }
  Teuchos::SerialDenseSolver<int, double> solver;
  solver.setMatrix(Teuchos::rcpFromRef(A));
  solver.setVectors(Teuchos::rcpFromRef(c), Teuchos::rcpFromRef(b));
  solver.factorWithEquilibration(true);
  if (solver.factor() != 0 || solver.solve() != 0)
    throw std::runtime_error("Patch::interpolate_periodic: singular collocation matrix");
  return std::vector<double>(c.values(), c.values() + n);
}

std::array<double, 2> Patch::cp_coordinates(int A) const {
  double g = kx_.greville(cp_i(A));
  g -= length() * std::floor(g / length());
  return {g, y_[A]};
}

void Patch::element_control_points(int ex, int ey, int* out) const {
  const int n1 = degree() + 1;
  for (int b = 0; b < n1; ++b)
    for (int a = 0; a < n1; ++a)
      out[a + n1 * b] = cp(kx_.first_basis(ex) + a, ky_.first_basis(ey) + b);
}

Patch::Point Patch::map(double xi, double eta) const {
  double Nx[5], dNx[5], Ny[5], dNy[5];
  const int ex = evaluate_basis(kx_, xi, Nx, dNx);
  const int ey = evaluate_basis(ky_, eta, Ny, dNy);
  const int n1 = degree() + 1;
  Point p{xi, 0.0, 0.0, 0.0};
  for (int b = 0; b < n1; ++b)
    for (int a = 0; a < n1; ++a) {
      const double Y = y_[cp(kx_.first_basis(ex) + a, ky_.first_basis(ey) + b)];
      p.y += Nx[a] * Ny[b] * Y;
      p.y_xi += dNx[a] * Ny[b] * Y;
      p.y_eta += Nx[a] * dNy[b] * Y;
    }
  return p;
}

}  // namespace slipscale::geometry
