#include "homogenization/measures.hpp"

#include "assembly/face_loads.hpp"

namespace slipscale::homogenization {

StepMeasures measure_step(const assembly::FESystem& sys, const Vector& R,
                          const contact::MortarContact& contact, double pressure) {
  using geometry::master;
  using geometry::slave;
  const assembly::Discretization& d = sys.discretization();
  const double L = d.body(slave).length();
  StepMeasures m;
  m.t_T = assembly::face_sum(d, *sys.comm(), R, slave, geometry::outer_face(slave), 0) / L;
  m.k_m = pressure > 0 ? m.t_T / pressure : 0.0;
  m.F_fric = contact.friction_power() / L;
  const auto& I = sys.integrals();
  m.V1 = (I[slave].viscous + I[slave].damage) / L;
  m.V2 = (I[master].viscous + I[master].damage) / L;
  m.He1 = I[slave].heating_e / L;
  m.Hv1 = I[slave].heating_v / L;
  m.He2 = I[master].heating_e / L;
  m.Hv2 = I[master].heating_v / L;
  double surface = 0.0;  // the slave face's reference arc length Σ_A w_A⁰
  for (double w : contact.weight0()) surface += w;
  m.contact_fraction = contact.contact_length() / surface;
  m.max_penetration = contact.max_penetration();
  m.normal_force = contact.normal_force() / L;
  m.contact_t_T = contact.tangential_force() / L;
  return m;
}

void measure_stabilization(const Vector& u, const Vector& u_pred, const Vector& u_committed,
                           double stiffness, double scale, double dt, double L, StepMeasures& m) {
  Vector force(u, Teuchos::Copy), increment(u, Teuchos::Copy);
  force.update(-stiffness, u_pred, stiffness);
  increment.update(-1.0, u_committed, 1.0);
  m.stabilization_force = force.norm2() / scale;
  m.stabilization_power = force.dot(increment) / dt / L;
}

}  // namespace slipscale::homogenization
