// Strip-theory speed: transfer functions of the KCS over 50 wave lengths (target < 1 s, one core).
//   ./build/release/bench/propwave_bench --benchmark_filter=Strip
#include <benchmark/benchmark.h>

#include "propwave/io/hull_io.hpp"
#include "propwave/seakeeping/panel_motions.hpp"
#include "propwave/seakeeping/rankine.hpp"
#include "propwave/seakeeping/strip_theory.hpp"

using namespace propwave;

namespace {
StripModel kcs_model() {
  const Hull hull = io::read_station_csv(std::string(PROPWAVE_SOURCE_DIR) + "/examples/kcs_kp505/kcs_stations_model.csv", 230.0 / 31.6);
  StripShip s;
  s.lpp_m = 7.2785;
  s.draft_m = 10.8 / 31.6;
  s.lcg_from_midship_m = -0.0148 * 7.2785;
  s.kyy_m = 0.25 * 7.2785;
  s.displacement_m3 = 52030.0 / (31.6 * 31.6 * 31.6);
  return make_strip_model(hull, s);
}
}  // namespace

// Argument 0: STF (the default); 1: Gerritsma & Beukelman's formulation, which has no
// diffraction problem of its own (one section solve a frequency instead of two).
static void BM_StripTheoryKcsFiftyWaveLengths(benchmark::State& st) {
  const StripModel m = kcs_model();
  const Water w = fresh_water(15.0);
  StripOptions o;
  if (st.range(0) == 1) o.formulation = StripFormulation::gerritsma_beukelman;
  for (auto _ : st)
    for (int i = 0; i < 50; ++i) benchmark::DoNotOptimize(head_sea_response(m, o, 0.5 + 1.5 * i / 49.0, 2.196, w));
}
BENCHMARK(BM_StripTheoryKcsFiftyWaveLengths)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The 3-D panel method: one wave length of the KCS (two panel solves, 12 panels per half
// girth, about 670 panels on the half hull).
//   ./build/release/bench/propwave_bench --benchmark_filter=Panel
static void BM_PanelMethodKcsOneWaveLength(benchmark::State& st) {
  const StripModel m = kcs_model();
  const PanelMesh mesh = make_panel_mesh(m, 12);
  const Water w = fresh_water(15.0);
  for (auto _ : st) benchmark::DoNotOptimize(head_sea_response_panel(m, mesh, PanelOptions{}, 1.15, 2.196, w));
}
BENCHMARK(BM_PanelMethodKcsOneWaveLength)->Unit(benchmark::kSecond)->Iterations(2);

// The forward-speed Rankine panel method: one wave length of the KCS (the same hull panels
// without the lid, 2000 free-surface panels, one complex LU of about 2700 unknowns).
//   ./build/release/bench/propwave_bench --benchmark_filter=Rankine
static void BM_RankinePanelKcsOneWaveLength(benchmark::State& st) {
  const StripModel m = kcs_model();
  const PanelMesh mesh = make_panel_mesh(m, 12, false);
  const Water w = fresh_water(15.0);
  for (auto _ : st) benchmark::DoNotOptimize(head_sea_response_rankine(m, mesh, RankineOptions{}, 1.15, 2.196, w));
}
BENCHMARK(BM_RankinePanelKcsOneWaveLength)->Unit(benchmark::kSecond)->Iterations(1);
