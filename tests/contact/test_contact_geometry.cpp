// Contact geometry: closest-point projection onto a (deformed) periodic B-spline face and its
// images; mortar segmentation of the slave period against the master.
#include <gtest/gtest.h>

#include <cmath>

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
