// Assembly benchmark (Google Benchmark): residual + consistent tangent of the mechanics of the
// whole sample, summed into the Tpetra FECrsMatrix, for the default sample (2 × 15 × 9 quartic
// elements) and a ~10× larger one; and the Ogden material-point update alone.
//
//   ./build/perf/bench_assembly
//   OMP_NUM_THREADS=2 ./build-omp/perf/bench_assembly      (OpenMP Trilinos build)
//
// Counters: qp/s (quadrature points per second) and GFLOP/s, estimated from the element
// integrand's operation count 14 NB² + 62 NB per point (NB = (P+1)² basis functions; material
// work excluded, measured separately as points/s).
#include <benchmark/benchmark.h>

#include <Tpetra_Core.hpp>
#include <random>

#include "assembly/fe_system.hpp"
#include "contact/mortar_contact.hpp"
#include "geometry/sample.hpp"
#include "thermal/thermal_system.hpp"

namespace {

using namespace slipscale;

struct Setup {
  geometry::Sample sample;
  std::unique_ptr<assembly::Discretization> disc;
  std::unique_ptr<assembly::FESystem> sys;
  std::vector<assembly::BodyMaterial> mats{2};
  std::unique_ptr<Vector> u, R;
  long long qp = 0;
  double flops_per_qp = 0.0;

  Setup(int degree, int nx, int ny) {
    geometry::SampleSpec spec;
    spec.slave = {degree, nx, ny};
    spec.master = {degree, nx, ny};
    sample = geometry::build_sample(spec);
    auto comm = Tpetra::getDefaultComm();
    disc.reset(new assembly::Discretization({&sample.bodies[0], &sample.bodies[1]}, comm->getSize(),
                                            comm->getRank()));
    sys.reset(new assembly::FESystem(*disc, comm));
    // Elastic Ogden bodies (the foundation's benchmark) unless `viscous`.
    mats[1].law.mu_e = 0.625;
    mats[1].law.kappa_e = 7.5;
    for (auto& m : mats) m.law.mu_v = 0.0;
    u.reset(new Vector(sys->owned_map()));
    R.reset(new Vector(sys->owned_map()));
    u->randomize(-0.01, 0.01);
    const double NB = (degree + 1) * (degree + 1);
    for (const auto& q : sys->quadrature())
      qp += static_cast<long long>(q.num_elements()) * q.points;
    flops_per_qp = 14 * NB * NB + 62 * NB;
  }
};

void BM_Assembly(benchmark::State& state) {
  Setup s(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
          static_cast<int>(state.range(2)));
  for (auto _ : state) s.sys->assemble_mechanics(s.mats, 0.01, *s.u, *s.R, true);
  state.counters["elements"] = static_cast<double>(s.disc->num_elements());
  state.counters["dofs"] = static_cast<double>(s.disc->num_dofs());
  state.counters["qp/s"] = benchmark::Counter(static_cast<double>(s.qp) * state.iterations(),
                                              benchmark::Counter::kIsRate);
  state.counters["GFLOP/s"] = benchmark::Counter(1e-9 * s.flops_per_qp * s.qp * state.iterations(),
                                                 benchmark::Counter::kIsRate);
  state.counters["threads"] = ExecSpace().concurrency();
}
BENCHMARK(BM_Assembly)
    ->Args({4, 15, 9})   // default sample
    ->Args({4, 48, 28})  // ~10x the elements
    ->Args({2, 15, 9})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// n random in-plane right Cauchy–Green states near the identity (same on every run).
Kokkos::View<double* [3]> random_strains(int n) {
  Kokkos::View<double* [3]> c("c", n);
  auto ch = Kokkos::create_mirror_view(c);
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> d(-0.1, 0.1);
  for (int i = 0; i < n; ++i) {
    ch(i, 0) = 1.0 + d(gen);
    ch(i, 1) = 1.0 + d(gen);
    ch(i, 2) = 0.5 * d(gen);
  }
  Kokkos::deep_copy(c, ch);
  return c;
}

void BM_MaterialPoint(benchmark::State& state) {
  const int n = 4096;
  const auto c = random_strains(n);
  material::ElasticOgden m;
  for (auto _ : state) {
    double sum = 0.0;
    Kokkos::parallel_reduce(
        "slipscale::perf::material_point", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const int i, double& acc) {
          const double ci[3] = {c(i, 0), c(i, 1), c(i, 2)};
          material::ElasticOgden::Response r;
          m.response(ci, r);
          acc += r.S[0] + r.D[0][0];
        },
        sum);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MaterialPoint)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Full thermo-viscoelastic update (exponential map + local Newton + algorithmic tangent by AD)
// at 4096 points: arg 0 = viscoelastic, 1 = viscoelastic with damage, 2 = elastic branch only.
void BM_ViscoelasticPoint(benchmark::State& state) {
  using State = material::ThermoViscoelastic::State;
  const int n = 4096;
  const auto c = random_strains(n);
  Kokkos::View<State*> old("old", n), next("next", n);
  material::ThermoViscoelastic m;
  m.damage = state.range(0) == 1;
  if (state.range(0) == 2) m.mu_v = 0.0;
  for (auto _ : state) {
    double sum = 0.0;
    Kokkos::parallel_reduce(
        "slipscale::perf::viscoelastic_point", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const int i, double& acc) {
          const double ci[3] = {c(i, 0), c(i, 1), c(i, 2)}, c0[3] = {1.0, 1.0, 0.0};
          State s;
          material::ThermoViscoelastic::Response r;
          m.update(ci, c0, 300.0, 0.01, old(i), s, r);
          next(i) = s;
          acc += r.S[0] + r.D[0][0];
        },
        sum);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ViscoelasticPoint)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// Assembly of the default sample with the default viscoelastic law (both bodies): residual and
// tangent (arg 1) or the residual alone (arg 0: Newton's last check of a step).
void BM_AssemblyViscoelastic(benchmark::State& state) {
  Setup s(4, 15, 9);
  for (auto& m : s.mats) m.law.mu_v = 5.0 * m.law.mu_e;
  const bool with_matrix = state.range(0) == 1;
  for (auto _ : state) s.sys->assemble_mechanics(s.mats, 0.01, *s.u, *s.R, with_matrix);
  state.counters["qp/s"] = benchmark::Counter(static_cast<double>(s.qp) * state.iterations(),
                                              benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AssemblyViscoelastic)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// Mortar contact of the default sample (quartic/quartic, k₀ = 0.2): the slave pressed down until
// contact carries t̄_N = 1 MPa and moved 0.1 µm since the step start (sliding). One evaluation =
// the values pass over every integration point and the gradient (arg 0) or gradient + Hessian
// (arg 1, nested SFad) pass over the points of spans with active control points.
void BM_MortarContact(benchmark::State& state) {
  Setup s(4, 15, 9);
  contact::ContactOptions co;
  co.friction = 0.2;
  contact::MortarContact c(*s.disc, s.sys->owned_map(), co);
  Vector u(s.sys->owned_map());
  const double delta = c.rigid_approach(u, 1.0 * s.sample.bodies[0].length());
  const int ns = s.sample.bodies[0].num_cp_x();
  const size_t nf = contact::MortarContact::face_dofs(*s.disc).size();
  std::vector<double> fu(nf, 0.0), fu_old(nf, 0.0);
  for (int i = 0; i < ns; ++i) fu[2 * i + 1] = fu_old[2 * i + 1] = -delta, fu_old[2 * i] = -0.1;
  c.begin_step(fu_old);
  std::vector<double> R, K;
  const bool with_matrix = state.range(0) == 1;
  for (auto _ : state) c.face_block(fu, R, K, with_matrix);
  int active = 0;
  for (int st : c.state()) active += st != 0;
  state.counters["segments"] = c.num_segments();
  state.counters["active_control_points"] = active;
  state.counters["segments/s"] = benchmark::Counter(
      static_cast<double>(c.num_segments()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["evaluations/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MortarContact)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Thermal phase kernels on the default sample: the conduction matrix of both bodies on a
// deformed configuration ("slipscale::thermal::conduction"), and the mortar matrices D, M of the
// contact face ("slipscale::contact::mortar_matrices") with the slave pressed to 1 MPa.
void BM_ThermalConduction(benchmark::State& state) {
  Setup s(4, 15, 9);
  std::vector<GO> none;
  thermal::ThermalSystem ts(*s.sys, none);
  for (auto _ : state) ts.assemble(*s.u, {1.0, 1.0}, {0.0, 0.0});
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(s.qp) * state.iterations(),
                                                  benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ThermalConduction)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MortarMatrices(benchmark::State& state) {
  Setup s(4, 15, 9);
  contact::ContactOptions co;
  contact::MortarContact c(*s.disc, s.sys->owned_map(), co);
  Vector u(s.sys->owned_map());
  const double delta = c.rigid_approach(u, 1.0 * s.sample.bodies[0].length());
  const int ns = s.sample.bodies[0].num_cp_x();
  std::vector<double> fu(contact::MortarContact::face_dofs(*s.disc).size(), 0.0);
  for (int i = 0; i < ns; ++i) fu[2 * i + 1] = -delta;
  for (auto _ : state) benchmark::DoNotOptimize(c.mortar_matrices(fu));
  state.counters["evaluations/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MortarMatrices)->Unit(benchmark::kMillisecond)->UseRealTime();

/// A plain FMA loop over a fixed amount of work (256 independent items of 8 chains), spread
/// over the execution space's threads: the speed-up this machine gives at a thread count, the
/// yardstick for the kernels' speed-up (perf/thread_scaling.py).
void BM_FmaLoop(benchmark::State& state) {
  constexpr int items = 256, steps = 20000;
  Kokkos::View<double*> out("slipscale::bench::fma", items);
  for (auto _ : state) {
    Kokkos::parallel_for(
        "slipscale::bench::fma", Kokkos::RangePolicy<ExecSpace>(0, items),
        KOKKOS_LAMBDA(const int i) {
          double a[8];
          for (int c = 0; c < 8; ++c) a[c] = 1e-3 * (i + c);
          for (int k = 0; k < steps; ++k)
            for (int c = 0; c < 8; ++c) a[c] = a[c] * 0.9999999 + 1e-7;
          double sum = 0.0;
          for (int c = 0; c < 8; ++c) sum += a[c];
          out(i) = sum;
        });
    Kokkos::fence();
  }
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * 8 * steps * items * static_cast<double>(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate);
  state.counters["threads"] = ExecSpace().concurrency();
}
BENCHMARK(BM_FmaLoop)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard guard(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
