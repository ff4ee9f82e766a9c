// Benchmarks of the vortex lattice (docs/benchmarks.md records the numbers).
//   ./build/release/bench/propwave_bench --benchmark_filter=Vlm
#include <benchmark/benchmark.h>

#include "propwave/io/case_file.hpp"
#include "propwave/propeller/vlm_solver.hpp"
#include "propwave/study/pipeline.hpp"

using namespace propwave;

namespace {
// The reference case with three encounter periods in all (1 start-up + 2 analysed).
const StudyConfig& vlm_case() {
  static const StudyConfig cfg = io::read_case_file(std::string(PROPWAVE_SOURCE_DIR) + "/examples/kcs_kp505/vlm.toml",
                                                    {"time.encounter_periods=2"});
  return cfg;
}
const WaveCase& reference_wave() {
  static const WaveCase wc = evaluate_wave_case(vlm_case(), 1.15, 1.0 / 60.0);
  return wc;
}
}  // namespace

// One steady open-water point of the KP505-equivalent (16 x 8 lattice, aligned wake) at the
// reference case's J.
static void BM_VlmSteadyOpenWaterPoint(benchmark::State& st) {
  const VlmSolver solver(vlm_case().solver_settings, vlm_case().propeller);
  const auto& op = reference_wave().operating;
  for (auto _ : st) benchmark::DoNotOptimize(solver.steady(op.advance_speed_mps, op.n_rps, vlm_case().water));
}
BENCHMARK(BM_VlmSteadyOpenWaterPoint)->Unit(benchmark::kMillisecond);

// The same point with the force-free wake (wake_alignment = "force_free", docs/models.md).
static void BM_VlmSteadyOpenWaterPointForceFreeWake(benchmark::State& st) {
  Settings settings = vlm_case().solver_settings;
  settings.set("wake_alignment", std::string("force_free"));
  const VlmSolver solver(settings, vlm_case().propeller);
  const auto& op = reference_wave().operating;
  for (auto _ : st) benchmark::DoNotOptimize(solver.steady(op.advance_speed_mps, op.n_rps, vlm_case().water));
}
BENCHMARK(BM_VlmSteadyOpenWaterPointForceFreeWake)->Unit(benchmark::kMillisecond);

// The reference motion case (lambda/L 1.15, H/lambda 1/60, heave + pitch): 1 start-up and 2
// analysed encounter periods (58 revolutions) at 6 deg a step, time-domain lattice.
static void BM_VlmMotionCase(benchmark::State& st) {
  const auto solver = make_solver("vlm", vlm_case().solver_settings, vlm_case().propeller);
  const CaseSpec spec{"bench", 0, MotionConfig::heave_pitch};
  for (auto _ : st) benchmark::DoNotOptimize(run_case(vlm_case(), reference_wave(), spec, *solver));
}
BENCHMARK(BM_VlmMotionCase)->Unit(benchmark::kSecond)->Iterations(1);

// The same case behind the hull: the illustrative single-screw wake field of examples/wakes/
// (docs/validation.md, "In a wake field"); the cost of the field's lookups at every point.
static void BM_VlmMotionCaseInAWakeField(benchmark::State& st) {
  static const StudyConfig cfg = io::read_case_file(
      std::string(PROPWAVE_SOURCE_DIR) + "/examples/kcs_kp505/vlm.toml",
      {"time.encounter_periods=2", "wake_field.file=\"../wakes/synthetic_single_screw.csv\"", "wake_field.half_disc=true"});
  const auto solver = make_solver("vlm", cfg.solver_settings, cfg.propeller);
  const CaseSpec spec{"bench", 0, MotionConfig::heave_pitch};
  for (auto _ : st) benchmark::DoNotOptimize(run_case(cfg, reference_wave(), spec, *solver));
}
BENCHMARK(BM_VlmMotionCaseInAWakeField)->Unit(benchmark::kSecond)->Iterations(1);

// The same case with the surrogate: the table built once (timed separately), then the case.
static void BM_VlmSurrogateTable(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(make_solver("vlm-surrogate", Settings("bench"), vlm_case().propeller));
}
BENCHMARK(BM_VlmSurrogateTable)->Unit(benchmark::kSecond)->Iterations(1);

static void BM_VlmSurrogateMotionCase(benchmark::State& st) {
  const auto solver = make_solver("vlm-surrogate", Settings("bench"), vlm_case().propeller);
  const CaseSpec spec{"bench", 0, MotionConfig::heave_pitch};
  for (auto _ : st) benchmark::DoNotOptimize(run_case(vlm_case(), reference_wave(), spec, *solver));
}
BENCHMARK(BM_VlmSurrogateMotionCase)->Unit(benchmark::kMillisecond);
