#pragma once
// Test helper: two flat bodies with non-matching meshes and different degrees (slave 3 × 7 × 3,
// master 2 × 10 × 4), elastic, the slave's outer face with u_x = 0 and the pressure t̄_N, the
// master clamped; the slave is held vertically by contact alone.
#include <memory>

#include "assembly/face_loads.hpp"
#include "assembly/mechanics_problem.hpp"
#include "contact/mortar_contact.hpp"
#include "geometry/sample.hpp"

namespace slipscale::testing {

struct FlatStack {
  geometry::Sample sample;
  std::unique_ptr<assembly::Discretization> disc;
  std::unique_ptr<assembly::FESystem> sys;
  std::unique_ptr<assembly::MechanicsProblem> prob;
  std::unique_ptr<contact::MortarContact> contact;
};

// Two flat bodies, non-matching meshes and degrees; slave outer face u_x = 0 and pressure t̄_N,
// master clamped; the slave is held vertically by contact alone.
inline FlatStack flat_stack(double tN, double penalty, double friction = 0.0) {
  auto comm = Tpetra::getDefaultComm();
  FlatStack f;
  geometry::SampleSpec spec;
  spec.roughness.type = "flat";
  spec.slave = {3, 7, 3};
  spec.master = {2, 10, 4};
  f.sample = geometry::build_sample(spec);
  f.disc.reset(new assembly::Discretization({&f.sample.bodies[0], &f.sample.bodies[1]},
                                            comm->getSize(), comm->getRank()));
  f.sys.reset(
      new assembly::FESystem(*f.disc, comm, 0, {contact::MortarContact::face_dofs(*f.disc)}));
  std::vector<assembly::BodyMaterial> mats(2);
  for (auto& m : mats) m.law.mu_v = 0.0;
  mats[1].law.mu_e = 0.625;
  mats[1].law.kappa_e = 7.5;
  f.prob.reset(new assembly::MechanicsProblem(*f.sys, mats));
  auto zero = [](double, double) { return 0.0; };
  f.prob->prescribe_face(0, geometry::Face::top, 0, zero);
  f.prob->prescribe_face(1, geometry::Face::bottom, 0, zero);
  f.prob->prescribe_face(1, geometry::Face::bottom, 1, zero);
  f.prob->set_external_force(*assembly::face_traction(*f.sys, 0, geometry::Face::top, 0.0, -tN));
  contact::ContactOptions co;
  co.penalty = penalty;
  co.friction = friction;
  co.enforcement = contact::Enforcement::augmented_lagrangian;
  f.contact.reset(new contact::MortarContact(*f.disc, f.sys->owned_map(), co));
  auto* c = f.contact.get();
  auto* sys = f.sys.get();
  f.prob->set_extra_terms(
      [c, sys](const Vector& u, Vector& R, bool with_matrix) { c->add(u, *sys, R, with_matrix); });
  return f;
}

}  // namespace slipscale::testing
