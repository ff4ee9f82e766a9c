// Benchmarks of the study pipeline (docs/benchmarks.md records the numbers).
//   ./build/release/bench/propwave_bench --benchmark_filter=Study
#include <benchmark/benchmark.h>

#include "propwave/io/case_file.hpp"
#include "propwave/study/runner.hpp"

using namespace propwave;

namespace {
const StudyConfig& paper() {
  static const StudyConfig cfg =
      io::read_case_file(std::string(PROPWAVE_SOURCE_DIR) + "/examples/kcs_kp505/paper.toml");
  return cfg;
}

class NullStore final : public CaseStore {
 public:
  std::optional<CaseSummary> finished(const CaseSpec&, const std::string&) const override {
    return std::nullopt;
  }
  void save(const CaseResult&, const std::string&) override {}
};

class NullProgress final : public ProgressSink {
 public:
  void case_done(const CaseSummary&, std::size_t, std::size_t, bool) override {}
};
}  // namespace

// Steps 1-4 for the nine wave cases.
static void BM_SelfPropulsionNineCases(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(evaluate_wave_cases(paper()));
}
BENCHMARK(BM_SelfPropulsionNineCases)->Unit(benchmark::kMicrosecond);

// The whole reference matrix (36 cases, 4 encounter periods at 4 deg/step) with the
// quasi-steady model on one thread, without file output.
static void BM_StudyQuasiSteadyOneThread(benchmark::State& st) {
  NullStore store;
  NullProgress progress;
  RunOptions opt;
  opt.jobs = 1;
  for (auto _ : st) benchmark::DoNotOptimize(run_study(paper(), opt, store, progress));
}
BENCHMARK(BM_StudyQuasiSteadyOneThread)->Unit(benchmark::kMillisecond);

// The same at the source's resolution, 1 deg per step.
static void BM_StudyQuasiSteadyOneDegree(benchmark::State& st) {
  StudyConfig cfg = paper();
  cfg.time.degrees_per_step = 1.0;
  NullStore store;
  NullProgress progress;
  RunOptions opt;
  for (auto _ : st) benchmark::DoNotOptimize(run_study(cfg, opt, store, progress));
}
BENCHMARK(BM_StudyQuasiSteadyOneDegree)->Unit(benchmark::kMillisecond);


