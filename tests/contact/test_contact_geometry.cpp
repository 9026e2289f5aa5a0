// Contact geometry: closest-point projection onto a (deformed) periodic B-spline face and its
// images; mortar segmentation of the slave period against the master.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "basis/quadrature.hpp"
#include "contact/mortar_segments.hpp"
#include "contact/weighted_gap.hpp"
#include "geometry/sample.hpp"

namespace {

using namespace slipscale;

TEST(SurfaceCurve, ProjectionOfPointsOnAndOffTheCurveAndItsImages) {
  geometry::SampleSpec spec;
  spec.roughness.type = "bilateral";
  spec.master = {3, 12, 4};
  const auto s = geometry::build_sample(spec);
  const auto& m = s.bodies[1];
  const int n = m.num_cp_x();
  contact::SurfaceCurve c(m, geometry::Face::top, std::vector<double>(n, 0.0),
                          std::vector<double>(n, 0.0));
  for (double xi : {0.37, 2.5, 6.1, 9.93}) {
    const auto p = c.eval(xi);
    for (int image : {0, 7, -3}) {
      const double shift = image * c.length();
      const auto on = c.project(p.x + shift, p.y);
      ASSERT_TRUE(on.converged);
      EXPECT_NEAR(on.xi, xi + shift, 1e-10);
      EXPECT_NEAR(on.distance, 0.0, 1e-12);
      // Off the curve along the normal: the same foot, the signed distance.
      for (double d : {0.05, -0.03}) {
        const auto off = c.project(p.x + shift + d * on.normal[0], p.y + d * on.normal[1]);
        ASSERT_TRUE(off.converged);
        EXPECT_NEAR(off.xi, xi + shift, 1e-9);
        EXPECT_NEAR(off.distance, d, 1e-12);
      }
    }
  }
}

/// The squared distance from p to the curve at ξ, and the local minima of it over
/// [x₀ − L, x₀ + L] by a dense scan (the reference for the projections below).
double distance2(const contact::SurfaceCurve& c, double px, double py, double xi) {
  const auto q = c.eval(xi);
  return (q.x - px) * (q.x - px) + (q.y - py) * (q.y - py);
}

std::vector<double> local_minima(const contact::SurfaceCurve& c, double px, double py, double x0) {
  const int n = 20000;
  const double L = c.length(), h = 2.0 * L / n;
  std::vector<double> minima;
  for (int k = 1; k < n; ++k) {
    const double xi = x0 - L + k * h;
    const double d = distance2(c, px, py, xi);
    if (!(d < distance2(c, px, py, xi - h) && d < distance2(c, px, py, xi + h))) continue;
    double a = xi - h, b = xi + h;  // refined by golden-section search
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    while (b - a > 1e-11) {
      const double x1 = b - g * (b - a), x2 = a + g * (b - a);
      if (distance2(c, px, py, x1) < distance2(c, px, py, x2))
        b = x2;
      else
        a = x1;
    }
    minima.push_back(0.5 * (a + b));
  }
  return minima;
}

/// The global minimum of the distance from p over the local minima of local_minima.
double global_distance(const contact::SurfaceCurve& c, double px, double py, double x0) {
  double best = 1e300;
  for (double xi : local_minima(c, px, py, x0)) best = std::min(best, distance2(c, px, py, xi));
  return std::sqrt(best);
}

// A face moved along x by more than half a period (bilateral-swapped's master had moved 6 µm in
// a 10 µm sample): the sampled search must still find the global foot. It sampled one period
// of ξ around p_x, which then held only part of the curve's images beside p, and from there
// it polished a local minimum.
TEST(SurfaceCurve, SampledProjectionOfAFaceMovedAlongXByMoreThanHalfAPeriod) {
  geometry::SampleSpec spec;
  spec.roughness.type = "bilateral";
  spec.roughness.swapped = true;
  spec.slave = {4, 15, 4};
  const auto s = geometry::build_sample(spec);
  const auto& m = s.bodies[0];  // the short wave (swapped)
  const int n = m.num_cp_x();
  const double L = m.length();
  int tested = 0;
  for (double shift : {0.0, 0.6, -0.7, 1.45}) {
    const contact::SurfaceCurve c(m, geometry::Face::bottom, std::vector<double>(n, shift * L),
                                  std::vector<double>(n, 0.0));
    for (double x = 0.1; x < L; x += 0.4)
      for (double dy : {-0.2, -0.8, -2.0}) {
        const double px = x + shift * L, py = c.eval(x).y + dy;
        const auto pr = c.project(px, py);
        ASSERT_TRUE(pr.converged);
        EXPECT_NEAR(std::abs(pr.distance), global_distance(c, px, py, x), 1e-9)
            << "shift " << shift << " L, p (" << px << ", " << py << ")";
        ++tested;
      }
  }
  EXPECT_EQ(tested, 4 * 25 * 3);
}

// A point over a valley deeper than the curve's radius of curvature has a closest point on
// each flank. Newton from a guess on the farther flank converges there; project_closest must
// return the nearer one, the global minimum of the distance (the mortar gap integrates g_N at
// such points, and a local foot made it jump between iterates).
TEST(SurfaceCurve, ClosestProjectionFindsTheGlobalFootWhereNewtonFindsALocalOne) {
  geometry::SampleSpec spec;
  spec.roughness.type = "unilateral";
  spec.slave = {4, 15, 4};
  const auto s = geometry::build_sample(spec);
  const auto& m = s.bodies[0];  // the rough face (slave bottom), seen from below its valleys
  const int n = m.num_cp_x();
  const contact::SurfaceCurve c(m, geometry::Face::bottom, std::vector<double>(n, 0.0),
                                std::vector<double>(n, 0.0));
  int tested = 0;
  for (double px = 0.25; px < c.length(); px += 0.5)
    for (double dy : {-1.5, -3.0, -4.5}) {
      const double py = c.eval(px).y + dy;
      const auto minima = local_minima(c, px, py, px);
      if (minima.size() < 2) continue;
      double best = 1e300, worst = -1.0, far = 0.0;
      for (double xi : minima) {
        const double d = distance2(c, px, py, xi);
        best = std::min(best, d);
        if (d > worst) worst = d, far = xi;
      }
      if (std::sqrt(worst) - std::sqrt(best) < 1e-3) continue;  // (nearly) symmetric
      const auto local = c.project(px, py, far);
      ASSERT_TRUE(local.converged);
      EXPECT_NEAR(std::abs(local.distance), std::sqrt(worst), 1e-6);  // Newton stays there
      const auto pr = c.project_closest(px, py, far);
      ASSERT_TRUE(pr.converged);
      EXPECT_NEAR(std::abs(pr.distance), std::sqrt(best), 1e-9) << "p (" << px << ", " << py << ")";
      ++tested;
    }
  EXPECT_GE(tested, 3);
}

TEST(MortarSegments, PartitionTheSlavePeriodFacingOneMasterSpanEach) {
  geometry::SampleSpec spec;
  spec.roughness.type = "flat";
  spec.slave = {2, 8, 3};
  spec.master = {3, 5, 3};
  const auto s = geometry::build_sample(spec);
  const auto& sp = s.bodies[0];
  const auto& mp = s.bodies[1];
  const contact::SurfaceCurve master(mp, geometry::Face::top,
                                     std::vector<double>(mp.num_cp_x(), 0.0),
                                     std::vector<double>(mp.num_cp_x(), 0.0));
  for (double slide : {0.0, 0.3, 3.37 * spec.length}) {
    // Rigid slide of the slave: u_x = slide on its face.
    const contact::SurfaceCurve slave(sp, geometry::Face::bottom,
                                      std::vector<double>(sp.num_cp_x(), slide),
                                      std::vector<double>(sp.num_cp_x(), 0.0));
    const auto segs = contact::mortar_segments(slave, master);
    double covered = 0.0;
    for (const auto& g : segs) {
      EXPECT_LT(g.eta0, g.eta1);
      covered += g.eta1 - g.eta0;
      // Inside one slave span and facing one master span (probe near both ends).
      const double hs = spec.length / 8, hm = spec.length / 5;
      EXPECT_GE(g.eta0, g.slave_span * hs - 1e-12);
      EXPECT_LE(g.eta1, (g.slave_span + 1) * hs + 1e-12);
      for (double f : {0.001, 0.999}) {
        const auto p = slave.eval(g.eta0 + f * (g.eta1 - g.eta0));
        const auto pr = master.project(p.x, p.y);
        EXPECT_EQ(static_cast<long>(std::floor(pr.xi / hm)), g.master_span) << "slide " << slide;
      }
    }
    EXPECT_NEAR(covered, spec.length, 1e-12);
    // 8 slave spans cut by the 5 master knots of a period (none coincide for these slides).
    EXPECT_EQ(segs.size(), slide == 0.0 ? 12u : 13u) << "slide " << slide;
  }
}

}  // namespace

namespace {

using namespace slipscale;

TEST(WeightedGaps, ExactForAFlatOffsetAndForARoughSlaveOverAFlatMaster) {
  geometry::SampleSpec spec;
  spec.slave = {3, 10, 3};
  spec.master = {2, 7, 3};
  for (const char* type : {"flat", "unilateral"}) {
    spec.roughness.type = type;
    const auto s = geometry::build_sample(spec);
    const auto& sp = s.bodies[0];
    const auto& mp = s.bodies[1];
    const contact::SurfaceCurve master(mp, geometry::Face::top,
                                       std::vector<double>(mp.num_cp_x(), 0.0),
                                       std::vector<double>(mp.num_cp_x(), 0.0));
    const double delta = 0.02;  // lift the slave off the master
    for (double slide : {0.0, spec.length, 2.6}) {
      const contact::SurfaceCurve slave(sp, geometry::Face::bottom,
                                        std::vector<double>(sp.num_cp_x(), slide),
                                        std::vector<double>(sp.num_cp_x(), delta));
      const auto segs = contact::mortar_segments(slave, master);
      const auto wg = contact::weighted_gaps(slave, master, segs, 8);
      // Reference: span-by-span Gauss integration on the slave alone (the master is y = 0).
      std::vector<double> gref(sp.num_cp_x(), 0.0), wref(sp.num_cp_x(), 0.0);
      const double h = spec.length / spec.slave.nx;
      for (int e = 0; e < spec.slave.nx; ++e)
        for (int q = 0; q < 8; ++q) {
          double t, w;
          basis::gauss_legendre(8, q, t, w);
          const double eta = (e + t) * h;
          const auto p = slave.eval(eta);
          const double dg = w * h * std::sqrt(p.tx * p.tx + p.ty * p.ty);
          int idx[5];
          double N[5];
          const int n = slave.basis(eta, idx, N);
          for (int a = 0; a < n; ++a) gref[idx[a]] += N[a] * p.y * dg, wref[idx[a]] += N[a] * dg;
        }
      for (int A = 0; A < sp.num_cp_x(); ++A) {
        EXPECT_GT(wg.weight[A], 0.0);
        EXPECT_NEAR(wg.weight[A], wref[A], 1e-12) << type << " slide " << slide;
        EXPECT_NEAR(wg.gap[A], gref[A], 1e-12) << type << " slide " << slide;
        if (std::string(type) == "flat") {
          EXPECT_NEAR(wg.weight[A], h, 1e-13);  // ∫ N_A dx of a uniform periodic B-spline
          EXPECT_NEAR(wg.gap[A], delta * h, 1e-13);
        }
      }
    }
  }
}

}  // namespace
