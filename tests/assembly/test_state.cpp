// Material-point history in the assembly: trial values during Newton, commit on convergence; an
// uncommitted (rejected) evaluation leaves the committed state untouched; bodies that model
// neither viscosity nor damage keep no state.
#include <gtest/gtest.h>

#include "assembly/fe_system.hpp"
#include "geometry/sample.hpp"

namespace {

using namespace slipscale;

TEST(MaterialState, TrialCommitAndNoStateForElasticBodies) {
  auto comm = Tpetra::getDefaultComm();
  geometry::SampleSpec spec;
  spec.slave = {2, 6, 3};
  spec.master = {2, 6, 3};
  const geometry::Sample sample = geometry::build_sample(spec);
  assembly::Discretization disc({&sample.bodies[0], &sample.bodies[1]}, comm->getSize(),
                                comm->getRank());
  assembly::FESystem sys(disc, comm);
  std::vector<assembly::BodyMaterial> mats(2);  // slave viscoelastic, master elastic
  mats[1].law.mu_v = 0.0;
  const double dt = 0.01;
  Vector u1(sys.owned_map()), u2(sys.owned_map()), u3(sys.owned_map());
  u1.randomize(-0.02, 0.02);
  u2.randomize(-0.02, 0.02);
  u3.randomize(-0.05, 0.05);
  Vector Ra(sys.owned_map()), Rb(sys.owned_map()), d(sys.owned_map());
  sys.assemble_mechanics(mats, dt, u1, Ra, false);
  sys.commit(u1);
  EXPECT_EQ(sys.committed_state(0).extent(0), size_t(sys.quadrature()[0].num_elements()));
  EXPECT_EQ(sys.committed_state(0).extent(1), size_t(sys.quadrature()[0].points));
  EXPECT_EQ(sys.committed_state(0).extent(2), 4u);  // C_v⁻¹ only: undamaged
  EXPECT_EQ(sys.committed_state(1).extent(0), 0u);  // elastic, undamaged: no state
  sys.assemble_mechanics(mats, dt, u2, Ra, false);
  sys.assemble_mechanics(mats, dt, u3, Rb, true);  // a rejected trial
  sys.assemble_mechanics(mats, dt, u2, Rb, false);
  d.update(1.0, Ra, -1.0, Rb, 0.0);
  // The committed state was not touched: equal up to round-off (the scatter sums in a fixed
  // order, so this is bitwise in practice).
  EXPECT_LE(d.normInf(), 1e-13 * Ra.normInf());
  // Committing u3 changes the history, hence the response at u2.
  sys.assemble_mechanics(mats, dt, u3, Rb, false);
  sys.commit(u3);
  sys.assemble_mechanics(mats, dt, u2, Rb, false);
  d.update(1.0, Ra, -1.0, Rb, 0.0);
  EXPECT_GT(d.normInf(), 1e-6 * Ra.normInf());
  EXPECT_GT(sys.integrals()[0].viscous, 0.0);
  EXPECT_EQ(sys.integrals()[1].viscous, 0.0);
  // An elastic body with damage keeps the damage maxima only.
  mats[1].law.damage = true;
  sys.assemble_mechanics(mats, dt, u2, Rb, false);
  EXPECT_EQ(sys.committed_state(1).extent(2), 2u);
}

}  // namespace
