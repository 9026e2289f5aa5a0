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
#include "geometry/sample.hpp"

namespace {

using namespace slipscale;

struct Setup {
  geometry::Sample sample;
  std::unique_ptr<assembly::Discretization> disc;
  std::unique_ptr<assembly::FESystem> sys;
  std::vector<material::ElasticOgden> mats{2};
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
    mats[1].mu = 0.625;
    mats[1].kappa = 7.5;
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
  for (auto _ : state) s.sys->assemble_mechanics(s.mats, *s.u, *s.R, true);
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

void BM_MaterialPoint(benchmark::State& state) {
  const int n = 4096;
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

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard guard(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
