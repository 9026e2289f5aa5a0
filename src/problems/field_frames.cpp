#include "problems/field_frames.hpp"

#include <cmath>

#include "contact/surface_curve.hpp"
#include "io/command_line.hpp"
#include "io/field_file.hpp"
#include "io/resolved_scene.hpp"
#include "problems/sliding_test.hpp"
#include "util/flat_state.hpp"
#include "util/raw_mpi.hpp"
#include "util/timers.hpp"

namespace slipscale::problems {

namespace {

const char* body_name(int b) {
  return b == geometry::slave ? "slave" : "master";
}

/// Append the scalar components of a host view (l, q, k) at point (l, q) to arrays.
template <class View>
void put(const View& v, int l, int q, std::vector<io::FieldArray*> arrays) {
  for (size_t k = 0; k < arrays.size(); ++k) arrays[k]->values.push_back(v(l, q, k));
}

/// A plain grid of a distributed vector: its owned entries, by global index.
io::FieldGrid owned_grid(const std::string& grid, const std::string& array, const Vector& v) {
  const auto map = v.getMap();
  io::FieldGrid g{
      grid, static_cast<long long>(map->getGlobalNumElements()), 0, false, {}, {{array, 1, {}}}};
  const auto h = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t l = 0; l < map->getNodeNumElements(); ++l) {
    g.my_points.push_back(map->getGlobalElement(static_cast<LO>(l)));
    g.arrays[0].values.push_back(h(l, 0));
  }
  return g;
}

}  // namespace

FieldFrames::FieldFrames(const io::Scene& scene, Teuchos::RCP<const Comm> comm,
                         const std::string& dir, const io::CheckpointData* restart)
    : scene_(scene),
      comm_(comm),
      interval_(scene.fields.interval * scene.T0),
      end_((scene.loading.ramp_time + scene.loading.drag_time) * scene.T0) {
  file_ = std::make_unique<io::FieldFile>(dir, util::raw_mpi(*comm), io::resolved_scene_yaml(scene),
                                          io::version_text(), restart != nullptr,
                                          restart ? restart->steps : 0);
}

FieldFrames::~FieldFrames() = default;

bool FieldFrames::due(double t) const {
  const double tol = 1e-9 * scene_.T0;
  return t >= next_ - tol || t >= end_ - tol;
}

void FieldFrames::restore(const std::vector<double>& flat) {
  util::FlatReader r(flat, "fields");
  next_ = r.get();
  r.done();
}

void FieldFrames::collect(detail::SlidingModel& m, const Vector& u,
                          const homogenization::StepPoint& p) {
  util::ScopedTimer timer(util::Phase::field_output);
  // The slave drawn over the master: its periodic image moved back by whole periods L.
  const double shift = -m.L * std::floor(p.slip / m.L + 1e-12);
  grids_.clear();
  for (int b = 0; b < 2; ++b)
    grids_.push_back(body_grid(m, u, p.dt, b, b == geometry::slave ? shift : 0.0));
  io::FieldGrid face;
  face_grid(m, u, p.dt, shift, face);
  grids_.push_back(std::move(face));
}

/// Body b's Gauss points as a structured grid: row ey·(P+1) + qy, column ex·(P+1) + qx.
io::FieldGrid FieldFrames::body_grid(detail::SlidingModel& m, const Vector& u, double dt, int b,
                                     double shift) const {
  const auto& q = m.sys.quadrature()[b];
  const int ppd = static_cast<int>(std::lround(std::sqrt(q.points)));
  const geometry::Patch& patch = m.sample.bodies[b];
  io::FieldGrid g{body_name(b), patch.nx() * ppd, patch.ny() * ppd, false, {}, {}};
  const auto pf = m.sys.point_fields(m.prob.materials(), dt, u, b);
  auto host = [](const auto& v) {
    return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  };
  const auto x = host(pf.x), uu = host(pf.u), s = host(pf.stress), dmg = host(pf.damage);
  const auto ve = host(pf.viscous_strain), dis = host(pf.dissipation);
  const auto elements = host(q.elements);
  const bool damage = m.prob.materials()[b].law.damage;
  g.arrays = {{"x", 3, {}},
              {"displacement", 3, {}},
              {"sigma_xx", 1, {}},
              {"sigma_yy", 1, {}},
              {"sigma_xy", 1, {}},
              {"von_mises_inplane", 1, {}},
              {"viscous_strain", 1, {}},
              {"dissipation", 1, {}}};
  if (damage) g.arrays.insert(g.arrays.end(), {{"Xi_e", 1, {}}, {"Xi_v", 1, {}}});
  auto& A = g.arrays;
  for (int l = 0; l < q.num_elements(); ++l) {
    int be, ex, ey;
    m.disc.element_location(elements(l), be, ex, ey);
    for (int iq = 0; iq < q.points; ++iq) {
      const long long row = ey * ppd + iq / ppd, col = ex * ppd + iq % ppd;
      g.my_points.push_back(row * g.nx + col);
      A[0].values.insert(A[0].values.end(), {x(l, iq, 0) + shift, x(l, iq, 1), 0.0});
      A[1].values.insert(A[1].values.end(), {uu(l, iq, 0), uu(l, iq, 1), 0.0});
      put(s, l, iq, {&A[2], &A[3], &A[4], &A[5]});
      A[6].values.push_back(ve(l, iq));
      A[7].values.push_back(dis(l, iq));
      if (damage) put(dmg, l, iq, {&A[8], &A[9]});
    }
  }
  return g;
}

void FieldFrames::face_grid(detail::SlidingModel& m, const Vector& u, double dt, double shift,
                            io::FieldGrid& g) const {
  const geometry::Patch& patch = m.sample.bodies[geometry::slave];
  const int P = patch.degree(), n = patch.num_cp_x();
  const std::vector<double> fu = m.contact.face_values(u);
  std::vector<double> ux(n), uy(n);
  for (int i = 0; i < n; ++i) ux[i] = fu[2 * i], uy[i] = fu[2 * i + 1];
  const contact::SurfaceCurve curve(patch, geometry::contact_face(geometry::slave), ux, uy);
  const int ns = patch.nx() * (P + 1);
  g = {"slave_face", ns, 1, true, {}, {}};
  g.arrays = {{"x", 3, {}},
              {"pressure", 1, {}},
              {"traction", 1, {}},
              {"slip_rate", 1, {}},
              {"active", 1, {}}};
  const bool thermal = m.thermal != nullptr;
  if (thermal) g.arrays.push_back({"conductance", 1, {}});
  if (comm_->getRank() != 0) return;  // the face is replicated: rank 0 writes it
  const auto& p = m.contact.pressure();
  const auto& t = m.contact.traction();
  const auto& s = m.contact.normalized_slip();
  const auto& state = m.contact.state();
  const auto& th = scene_.thermal;
  std::vector<int> idx(P + 1);
  std::vector<double> N(P + 1);
  for (int j = 0; j < ns; ++j) {
    const double xi = (j + 0.5) * curve.length() / ns;
    const auto c = curve.eval(xi);
    const int nb = curve.basis(xi, idx.data(), N.data());
    double v[5] = {};
    for (int k = 0; k < nb; ++k) {
      const int a = idx[k];
      v[0] += N[k] * p[a];
      v[1] += N[k] * t[a];
      v[2] += N[k] * s[a] / dt;
      v[3] += N[k] * (state[a] > 0 ? 1.0 : 0.0);
      v[4] += N[k] * (state[a] > 0 ? th.k_c * std::pow(p[a], th.exponent) : 0.0);
    }
    g.my_points.push_back(j);
    g.arrays[0].values.insert(g.arrays[0].values.end(), {c.x + shift, c.y, 0.0});
    for (int k = 0; k < 4; ++k) g.arrays[1 + k].values.push_back(v[k]);
    if (thermal) g.arrays[5].values.push_back(v[4]);
  }
}

void FieldFrames::write(detail::SlidingModel& m, const Vector& u,
                        const homogenization::StepPoint& p) {
  util::ScopedTimer timer(util::Phase::field_output);
  // Control points: displacement per dof, temperature per node (owned rows).
  grids_.push_back(owned_grid("control_point_dofs", "u", u));
  if (m.thermal) {
    grids_.push_back(owned_grid("control_point_nodes", "temperature", m.thermal->temperature()));
    for (int b = 0; b < 2; ++b) {
      const auto T = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                         m.thermal->point_temperatures(b));
      io::FieldArray a{"temperature", 1, {}};
      for (size_t l = 0; l < T.extent(0); ++l)
        for (size_t q = 0; q < T.extent(1); ++q) a.values.push_back(T(l, q));
      grids_[b].arrays.push_back(std::move(a));
    }
  }
  file_->write_frame(p.step, p.t, p.t / scene_.T0, grids_);
  grids_.clear();
  if (interval_ > 0.0) next_ = (std::floor(p.t / interval_ + 1e-9) + 1.0) * interval_;
}

}  // namespace slipscale::problems
