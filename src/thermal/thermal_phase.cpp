#include "thermal/thermal_phase.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <cmath>
#include <stdexcept>

#include "assembly/face_loads.hpp"
#include "assembly/fe_system.hpp"
#include "assembly/vector_values.hpp"
#include "contact/mortar_contact.hpp"
#include "solvers/linear_solver.hpp"
#include "thermal/nitsche_contact.hpp"
#include "thermal/thermal_system.hpp"
#include "util/flat_state.hpp"
#include "util/timers.hpp"

namespace slipscale::thermal {

using Teuchos::RCP;
using Teuchos::rcp;

namespace {

/// Global nodes of face f of body b, in control-point order.
std::vector<GO> face_nodes(const assembly::Discretization& d, int b, geometry::Face f) {
  const std::vector<long long> n = d.face_nodes(b, f);
  return std::vector<GO>(n.begin(), n.end());
}

Teuchos::ParameterList with_default_solver(const Teuchos::ParameterList& p) {
  Teuchos::ParameterList q = p;
  if (!q.isParameter("type")) q.set("type", "KLU2");
  return q;
}

/// A prescribed row of the system before its elimination: the heat leaving there is
/// −(Kθ − load) summed over these rows.
struct FixedRow {
  std::vector<LO> cols;
  std::vector<double> vals;
  double load;
};

using MortarMatrices = contact::MortarContact::MortarMatrices;

/// w_A = Σ_B D_AB: the slave control points' current mortar weights.
std::vector<double> mortar_weights(const MortarMatrices& mm) {
  std::vector<double> w(mm.ns, 0.0);
  for (int A = 0; A < mm.ns; ++A)
    for (int B = 0; B < mm.ns; ++B) w[A] += mm.D[size_t(A) * mm.ns + B];
  return w;
}

/// The thermal contact of a step: the mortar matrices and weights w_A (the frictional heat's
/// partition, both schemes) and either the nodal scheme's H_A and block Kc (contact_conductance)
/// or Nitsche's (nitsche_contact.hpp).
struct ContactConductance {
  MortarMatrices mm;
  std::vector<double> H, w, Kc;
  bool nodal = true;
  NitscheContact nitsche;
};

}  // namespace

struct ThermalPhase::Impl {
  assembly::FESystem& mech;
  ThermalOptions opt;
  std::vector<double> theta_bar;
  double theta0;
  std::vector<GO> slave_face, master_face, slave_top, master_bottom, contact_nodes;
  std::vector<GO> slave_row1, interface_nodes;  // Nitsche's block: contact nodes, second row
  std::vector<GO> row1_dofs;                    // mechanical dofs of the slave's second row
  std::unique_ptr<ThermalSystem> system;
  std::unique_ptr<solvers::LinearSolver> linear;
  RCP<Vector> theta, theta_old, flux, rhs, prescribed, rmask, cmask;
  bool started = false, solved = false;
  RCP<const Map> face_map;     // slave top nodes, replicated on every rank
  RCP<const Map> contact_map;  // interface_nodes, replicated
  RCP<const Import> face_import, contact_import, col_import, row1_import;
  RCP<const Map> row1_map;         // row1_dofs, replicated
  std::vector<double> top_weight;  // ∫ N_a dx over the slave's outer face (Σ = L)
  std::vector<double> conductivity;
  double L = 1.0;

  ContactConductance conductance(const Vector& u, const contact::MortarContact& contact);
  std::vector<double> row1_displacements(const Vector& u) const;
  double loads(const contact::MortarContact& contact, const MortarMatrices& mm,
               const std::vector<double>& w, double c_dt, double gamma1, bool transient,
               bool with_sources, Vector& load);
  std::vector<FixedRow> eliminate_prescribed(const Vector& load);
  void solve_linear(ThermalStep& out);
  void results(const std::vector<FixedRow>& fixed, const ContactConductance& cc, double c_dt,
               bool transient, ThermalStep& out);
  void interface_results(const ContactConductance& cc, ThermalStep& out);

  Impl(assembly::FESystem& m, const ThermalOptions& o, std::vector<double> tb, double t0)
      : mech(m), opt(o), theta_bar(std::move(tb)), theta0(t0) {
    using geometry::master;
    using geometry::slave;
    const auto& d = mech.discretization();
    L = d.body(slave).length();
    slave_face = face_nodes(d, slave, geometry::contact_face(slave));
    master_face = face_nodes(d, master, geometry::contact_face(master));
    slave_top = face_nodes(d, slave, geometry::outer_face(slave));
    master_bottom = face_nodes(d, master, geometry::outer_face(master));
    contact_nodes = slave_face;
    contact_nodes.insert(contact_nodes.end(), master_face.begin(), master_face.end());
    const auto& sp = d.body(slave);
    for (int i = 0; i < sp.num_cp_x(); ++i) {
      slave_row1.push_back(d.node(slave, sp.cp(i, 1)));
      for (int c = 0; c < 2; ++c) row1_dofs.push_back(2 * slave_row1.back() + c);
    }
    interface_nodes = contact_nodes;
    interface_nodes.insert(interface_nodes.end(), slave_row1.begin(), slave_row1.end());
    // The dense interface block: Nitsche's couples the slave's second row too.
    system =
        std::make_unique<ThermalSystem>(mech, opt.nodal_contact ? contact_nodes : interface_nodes);
    linear = std::make_unique<solvers::LinearSolver>(with_default_solver(opt.linear));
    auto map = system->owned_map();
    theta = rcp(new Vector(map));
    theta_old = rcp(new Vector(map));
    flux = rcp(new Vector(map));
    rhs = rcp(new Vector(map));
    prescribed = rcp(new Vector(map));
    rmask = rcp(new Vector(map));
    const Tpetra::global_size_t invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
    auto comm = mech.comm();
    face_map = rcp(new Map(invalid, slave_top.data(), slave_top.size(), 0, comm));
    contact_map = rcp(new Map(invalid, interface_nodes.data(), interface_nodes.size(), 0, comm));
    row1_map = rcp(new Map(invalid, row1_dofs.data(), row1_dofs.size(), 0, comm));
    row1_import = rcp(new Import(mech.owned_map(), row1_map));
    face_import = rcp(new Import(map, face_map));
    contact_import = rcp(new Import(map, contact_map));
    conductivity.resize(2);
    for (int b = 0; b < 2; ++b) {
      conductivity[b] = opt.k_theta0 + opt.k_theta1 * (theta_bar[b] - theta0);
      if (!(conductivity[b] > 0.0))
        throw std::invalid_argument(
            std::string("ThermalPhase: the conductivity k_θ0 + k_θ1 (θ̄ − θ₀) of the ") +
            geometry::body_name(b) + " is " + std::to_string(conductivity[b]) +
            "; allowed: positive");
    }
    // Nodal heat inflow h̄ᶜ ∫ N_a dx on the slave's outer face (projected length; the face stays
    // flat and unstretched: it only translates); the master's outer face is prescribed.
    top_weight = assembly::face_weights(d.body(slave));
    {
      auto fv = flux->getLocalViewHost(Tpetra::Access::OverwriteAll);
      auto mv = rmask->getLocalViewHost(Tpetra::Access::OverwriteAll);
      auto pv = prescribed->getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (size_t l = 0; l < map->getNodeNumElements(); ++l) fv(l, 0) = mv(l, 0) = pv(l, 0) = 0.0;
      for (size_t a = 0; a < slave_top.size(); ++a) {
        const LO l = map->getLocalElement(slave_top[a]);
        if (l != Teuchos::OrdinalTraits<LO>::invalid()) fv(l, 0) = top_weight[a] * opt.heat_flux;
      }
      for (GO n : master_bottom) {
        const LO l = map->getLocalElement(n);
        if (l != Teuchos::OrdinalTraits<LO>::invalid()) mv(l, 0) = 1.0;
      }
    }
  }
};

ThermalPhase::ThermalPhase(assembly::FESystem& mech, const ThermalOptions& options,
                           std::vector<double> theta_bar, double theta0)
    : impl_(std::make_unique<Impl>(mech, options, std::move(theta_bar), theta0)) {}

ThermalPhase::~ThermalPhase() = default;

const Vector& ThermalPhase::temperature() const {
  return *impl_->theta;
}
Teuchos::RCP<const Map> ThermalPhase::node_map() const {
  return impl_->system->owned_map();
}

ThermalStep ThermalPhase::solve(const Vector& u, const contact::MortarContact& contact) {
  return solve_step(u, contact, 0.0, 0.0, false);
}

ThermalStep ThermalPhase::solve_transient(const Vector& u, const contact::MortarContact& contact,
                                          double dt) {
  if (!(dt > 0.0))
    throw std::invalid_argument("ThermalPhase::solve_transient: dt must be positive");
  return solve_step(u, contact, dt, 0.0, false);
}

ThermalStep ThermalPhase::solve_coupled(const Vector& u, const contact::MortarContact& contact,
                                        double dt, double gamma1) {
  if (!(dt > 0.0)) throw std::invalid_argument("ThermalPhase::solve_coupled: dt must be positive");
  return solve_step(u, contact, dt, gamma1, true);
}

std::vector<double> ThermalPhase::save_state() const {
  util::FlatWriter w;
  w.put(impl_->started ? 1.0 : 0.0);
  w.put(impl_->solved ? 1.0 : 0.0);
  w.put(assembly::local_values(*impl_->theta));
  w.put(assembly::local_values(*impl_->theta_old));
  return std::move(w.values());
}

void ThermalPhase::restore_state(const std::vector<double>& flat) {
  util::FlatReader r(flat, "thermal");
  impl_->started = r.get() != 0.0;
  impl_->solved = r.get() != 0.0;
  assembly::set_local_values(*impl_->theta, r.get_vector(), "thermal");
  assembly::set_local_values(*impl_->theta_old, r.get_vector(), "thermal");
  r.done();
}

Kokkos::View<double**> ThermalPhase::point_temperatures(int b) {
  return impl_->system->point_values(*impl_->theta, b);
}

namespace {

/// The nodal thermal contact of a step (DESIGN.md §1.5; paper (5.16), (2.14)) through the
/// frozen pressure and active set:
/// per active slave control point the conductance H_A = k_c p_A^a acting on the weighted jump
/// ϑ̃_A = Σ_B D_AB θ_B − Σ_C M_AC θ_C, from the energy Σ_A H_A ϑ̃_A²/(2 w_A): a uniform jump ϑ
/// carries the flux k_c p^a ϑ per unit area. Kc over the contact nodes (slave face, master face).

ContactConductance contact_conductance(const contact::MortarContact& contact, const Vector& u,
                                       const ThermalOptions& opt) {
  ContactConductance c;
  c.mm = contact.mortar_matrices(u);
  c.w = mortar_weights(c.mm);
  const auto& mm = c.mm;
  const int ns = mm.ns, nm = mm.nm, nc = ns + nm;
  const auto& p = contact.pressure();
  c.H.assign(ns, 0.0);
  c.Kc.assign(size_t(nc) * nc, 0.0);
  std::vector<double> v(nc);
  for (int A = 0; A < ns; ++A) {
    if (!(p[A] > 0.0) || !(c.w[A] > 0.0)) continue;
    c.H[A] = opt.k_c * std::pow(p[A], opt.exponent);
    for (int B = 0; B < ns; ++B) v[B] = mm.D[size_t(A) * ns + B];
    for (int C = 0; C < nm; ++C) v[ns + C] = -mm.M[size_t(A) * nm + C];
    const double k = c.H[A] / c.w[A];
    for (int i = 0; i < nc; ++i)
      if (v[i] != 0.0)
        for (int j = 0; j < nc; ++j) c.Kc[size_t(i) * nc + j] += k * v[i] * v[j];
  }
  return c;
}

}  // namespace

/// Displacements of the slave's second row of control points (x, y by column), on every rank.
std::vector<double> ThermalPhase::Impl::row1_displacements(const Vector& u) const {
  Vector r1(row1_map);
  r1.doImport(u, *row1_import, Tpetra::INSERT);
  std::vector<double> out(row1_dofs.size());
  auto v = r1.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t k = 0; k < out.size(); ++k) out[k] = v(row1_map->getLocalElement(row1_dofs[k]), 0);
  return out;
}

/// The thermal contact of a step by the scene's scheme (ThermalOptions::nodal_contact); both
/// keep the weights w_A that partition the frictional heat.
ContactConductance ThermalPhase::Impl::conductance(const Vector& u,
                                                   const contact::MortarContact& contact) {
  if (opt.nodal_contact) return contact_conductance(contact, u, opt);
  ContactConductance c;
  c.nodal = false;
  const std::vector<double> fu = contact.face_values(u);
  c.mm = contact.mortar_matrices(fu);
  c.w = mortar_weights(c.mm);
  const int ns = c.mm.ns, nm = c.mm.nm;
  const std::vector<double> face_u(fu.begin(), fu.begin() + 2 * ns);
  const std::vector<double> row1_u = row1_displacements(u);
  NitscheSettings st;
  st.k_c = opt.k_c;
  st.exponent = opt.exponent;
  st.conductivity = conductivity[geometry::slave];
  st.gap_tolerance = contact.options().tolerance;
  const auto& sp = mech.discretization().body(geometry::slave);
  st.stabilization = opt.nitsche_stabilization > 0.0 ? opt.nitsche_stabilization
                                                     : 1.0 / (8.0 * sp.degree() * sp.degree());
  c.nitsche =
      nitsche_contact(contact.interface_points(fu), contact.pressure(), nm, sp, face_u, row1_u, st);
  return c;
}

ThermalStep ThermalPhase::solve_step(const Vector& u, const contact::MortarContact& contact,
                                     double dt, double gamma1, bool with_sources) {
  Impl& m = *impl_;
  ThermalStep out;
  const bool transient = dt > 0.0;
  const double c_dt = transient ? m.opt.c0 / dt : 0.0;
  if (transient && !m.started) {
    // The transient starts from the last stationary (two-phase) field, or from this step's if
    // there is none: it then shows the dissipative heating, not the slow relaxation of an
    // arbitrary initial field (the diffusion time c₀H²/k is many T₀).
    m.started = true;
    if (!m.solved) solve_step(u, contact, 0.0, 0.0, false);
    m.theta_old->assign(*m.theta);
  }
  m.solved = true;
  // 1. Conduction on the frozen configuration (paper §4.2: k at θ̄⁽ˡ⁾), capacity if transient.
  const std::vector<double> area = m.system->assemble(u, m.conductivity, {c_dt, c_dt});
  // 2. Thermal contact through the frozen pressure and active set.
  const ContactConductance cc = m.conductance(u, contact);
  if (cc.nodal)
    m.system->add_block(m.contact_nodes, cc.Kc);
  else
    m.system->add_block(m.interface_nodes, cc.nitsche.K);
  // 3. ABP: flat bars of the current mean heights in perfect contact at θ̄⁽²⁾.
  const double H1 = area[0] / m.L, H2 = area[1] / m.L, h = m.opt.heat_flux;
  out.theta_abp_master = m.theta_bar[1] - h * H2 / m.conductivity[1];
  out.theta_abp_slave = m.theta_bar[1] + h * H1 / m.conductivity[0];
  // 4. OHP: θ = θ_ABP⁽²⁾ on the master's outer face, h̄ᶜ into the slave's (and, transient, the
  // capacity and sources).
  m.prescribed->update(out.theta_abp_master, *m.rmask, 0.0);
  Vector load(m.system->owned_map());
  out.sources = m.loads(contact, cc.mm, cc.w, c_dt, gamma1, transient, with_sources, load) / m.L;
  const std::vector<FixedRow> fixed = m.eliminate_prescribed(load);
  m.solve_linear(out);
  // 5. Results.
  m.results(fixed, cc, c_dt, transient, out);
  return out;
}

/// The full load: h̄ᶜ on the slave's outer face and, transient, (C/Δt) θₙ, the bulk dissipation
/// as a volume source and the frictional power, partitioned as in (2.11): γ⁽¹⁾P_A at slave
/// control point A, the rest
/// spread over the master by the mortar matrix (Σ_C M_AC/w_A = 1). Returns the total source.
double ThermalPhase::Impl::loads(const contact::MortarContact& contact, const MortarMatrices& mm,
                                 const std::vector<double>& w, double c_dt, double gamma1,
                                 bool transient, bool with_sources, Vector& load) {
  Impl& m = *this;
  auto& sys = *m.system;
  load.assign(*m.flux);
  double sources = 0.0;
  if (transient) {
    std::vector<Kokkos::View<double**>> bulk;
    if (with_sources) bulk = {m.mech.point_dissipation(0), m.mech.point_dissipation(1)};
    Vector capacity_and_bulk(sys.owned_map());
    sys.load(*m.theta_old, {c_dt, c_dt}, bulk, capacity_and_bulk);
    load.update(1.0, capacity_and_bulk, 1.0);
  }
  if (!(transient && with_sources)) return sources;
  const int ns = mm.ns, nm = mm.nm, nc = ns + nm;
  const auto& P = contact.friction_power_nodes();
  std::vector<double> surface(nc, 0.0);
  for (int A = 0; A < ns && A < static_cast<int>(P.size()); ++A) {
    surface[A] += gamma1 * P[A];
    if (w[A] > 0.0)
      for (int C = 0; C < nm; ++C)
        surface[ns + C] += (1.0 - gamma1) * P[A] * mm.M[size_t(A) * nm + C] / w[A];
  }
  auto lv = load.getLocalViewHost(Tpetra::Access::ReadWrite);
  for (int i = 0; i < nc; ++i) {
    sources += surface[i];
    const LO l = sys.owned_map()->getLocalElement(m.contact_nodes[i]);
    if (l != Teuchos::OrdinalTraits<LO>::invalid()) lv(l, 0) += surface[i];
  }
  for (const auto& I : m.mech.integrals()) sources += I.viscous + I.damage;
  return sources;
}

/// Symmetric elimination of θ = θ_ABP⁽²⁾: rhs = load − K θ_D, then identity rows/columns. The
/// prescribed rows and their loads are kept for the reactions (the heat leaving there).
std::vector<FixedRow> ThermalPhase::Impl::eliminate_prescribed(const Vector& load) {
  Impl& m = *this;
  RCP<FECrsMatrix> K = m.system->matrix();
  K->apply(*m.prescribed, *m.rhs);
  m.rhs->update(1.0, load, -1.0);
  if (m.col_import.is_null()) {
    m.col_import = rcp(new Import(m.system->owned_map(), K->getColMap()));
    m.cmask = rcp(new Vector(K->getColMap()));
  }
  m.cmask->doImport(*m.rmask, *m.col_import, Tpetra::INSERT);
  std::vector<FixedRow> fixed_rows;
  auto local = K->getLocalMatrixHost();
  auto rmask = m.rmask->getLocalViewHost(Tpetra::Access::ReadOnly);
  auto cmask = m.cmask->getLocalViewHost(Tpetra::Access::ReadOnly);
  auto rv = m.rhs->getLocalViewHost(Tpetra::Access::ReadWrite);
  auto pv = m.prescribed->getLocalViewHost(Tpetra::Access::ReadOnly);
  auto lv = load.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto rowmap = K->getRowMap();
  auto colmap = K->getColMap();
  K->beginModify();
  for (LO r = 0; r < static_cast<LO>(local.numRows()); ++r) {
    auto row = local.row(r);
    const LO diag = colmap->getLocalElement(rowmap->getGlobalElement(r));
    if (rmask(r, 0) != 0.0) {
      FixedRow saved{{}, {}, lv(r, 0)};
      for (LO k = 0; k < row.length; ++k) {
        saved.cols.push_back(row.colidx(k));
        saved.vals.push_back(row.value(k));
        row.value(k) = row.colidx(k) == diag ? 1.0 : 0.0;
      }
      fixed_rows.push_back(std::move(saved));
      rv(r, 0) = pv(r, 0);
    } else {
      for (LO k = 0; k < row.length; ++k)
        if (cmask(row.colidx(k), 0) != 0.0) row.value(k) = 0.0;
    }
  }
  K->endModify();
  return fixed_rows;
}

void ThermalPhase::Impl::solve_linear(ThermalStep& out) {
  Impl& m = *this;
  util::ScopedTimer timer(util::Phase::thermal_solve);
  m.linear->set_matrix(m.system->matrix());
  m.theta->assign(*m.prescribed);
  const auto ls = m.linear->solve(*m.rhs, *m.theta);
  out.linear_iterations = ls.iterations;
  if (!ls.converged) throw std::runtime_error("thermal phase: linear solve failed: " + ls.message);
}

/// The heat leaving through the prescribed rows: −(Kθ − load)_D summed; summing all rows, it
/// equals inflow + sources − storage, the balance checked with the storage ∫ c₀(θ − θₙ)/Δt dV
/// computed on its own. The macroscopic jump (4.1), the mean temperatures, and over the
/// contact the conducted heat, the mean microscopic jump and the conducting fraction.
void ThermalPhase::Impl::results(const std::vector<FixedRow>& fixed, const ContactConductance& cc,
                                 double c_dt, bool transient, ThermalStep& out) {
  Impl& m = *this;
  auto& sys = *m.system;
  RCP<FECrsMatrix> K = sys.matrix();
  Vector theta_col(K->getColMap());
  theta_col.doImport(*m.theta, *m.col_import, Tpetra::INSERT);
  double local_out = 0.0;
  {
    auto tc = theta_col.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (const FixedRow& r : fixed) {
      double s = -r.load;
      for (size_t k = 0; k < r.cols.size(); ++k) s += r.vals[k] * tc(r.cols[k], 0);
      local_out -= s;
    }
  }
  double outflow = 0.0;
  Teuchos::reduceAll(*m.mech.comm(), Teuchos::REDUCE_SUM, 1, &local_out, &outflow);
  out.outflow = outflow / m.L;
  if (transient) {
    Vector change(sys.owned_map()), stored(sys.owned_map()), ones(sys.owned_map());
    change.update(1.0, *m.theta, -1.0, *m.theta_old, 0.0);
    sys.load(change, {c_dt, c_dt}, {}, stored);
    ones.putScalar(1.0);
    out.storage = stored.dot(ones) / m.L;
    m.theta_old->assign(*m.theta);
  }
  const double supplied = m.opt.heat_flux + out.sources;
  out.balance = (out.outflow + out.storage - supplied) / (supplied != 0.0 ? supplied : 1.0);
  const auto means = sys.body_means(*m.theta);
  out.mean_slave = means[0];
  out.mean_master = means[1];
  m.interface_results(cc, out);
}

void ThermalPhase::Impl::interface_results(const ContactConductance& cc, ThermalStep& out) {
  Impl& m = *this;
  const MortarMatrices& mm = cc.mm;
  const std::vector<double>&H = cc.H, &w = cc.w;
  const int ns = mm.ns, nm = mm.nm;
  Vector top(m.face_map), face(m.contact_map);
  top.doImport(*m.theta, *m.face_import, Tpetra::INSERT);
  face.doImport(*m.theta, *m.contact_import, Tpetra::INSERT);
  auto tv = top.getLocalViewHost(Tpetra::Access::ReadOnly);
  double mean = 0.0;
  for (size_t a = 0; a < m.slave_top.size(); ++a)
    mean += m.top_weight[a] * tv(m.face_map->getLocalElement(m.slave_top[a]), 0);
  out.jump = mean / m.L - out.theta_abp_slave;  // (4.1)
  auto fv = face.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto node_theta = [&](int i) {
    return fv(m.contact_map->getLocalElement(m.interface_nodes[i]), 0);
  };
  if (!cc.nodal) {
    std::vector<double> theta(m.interface_nodes.size());
    for (size_t i = 0; i < theta.size(); ++i) theta[i] = node_theta(static_cast<int>(i));
    const NitscheResults r = nitsche_results(cc.nitsche, theta);
    const NitscheContact& nc = cc.nitsche;
    out.contact_heat = r.heat / m.L;
    out.contact_jump = r.mean_jump;
    out.contact_fraction = nc.total_length > 0.0 ? nc.conducting_length / nc.total_length : 0.0;
    return;
  }
  double heat = 0.0, jump_w = 0.0, active_w = 0.0, total_w = 0.0;
  for (int A = 0; A < ns; ++A) {
    total_w += w[A];
    if (H[A] == 0.0) continue;
    double jump = 0.0;
    for (int B = 0; B < ns; ++B) jump += mm.D[size_t(A) * ns + B] * node_theta(B);
    for (int C = 0; C < nm; ++C) jump -= mm.M[size_t(A) * nm + C] * node_theta(ns + C);
    heat += H[A] * jump;
    jump_w += jump;
    active_w += w[A];
  }
  out.contact_heat = heat / m.L;
  out.contact_jump = active_w > 0.0 ? jump_w / active_w : 0.0;
  out.contact_fraction = total_w > 0.0 ? active_w / total_w : 0.0;
}

}  // namespace slipscale::thermal
