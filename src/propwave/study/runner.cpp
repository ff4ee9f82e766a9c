#include "propwave/study/runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "propwave/core/parallel.hpp"

namespace propwave {

StudyResult run_study(const StudyConfig& cfg, const RunOptions& opt, CaseStore& store,
                      ProgressSink& progress) {
  StudyResult res;
  res.waves = evaluate_wave_cases(cfg);
  res.specs = expand_matrix(cfg, res.waves);
  res.cases.resize(res.specs.size());
  std::mutex mu;
  std::size_t done = 0;
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < res.specs.size(); ++i) {
    const std::string fp = opt.fingerprint + "/" + res.specs[i].id;
    std::optional<CaseSummary> prior;
    if (opt.resume) prior = store.finished(res.specs[i], fp);
    if (prior) {
      res.cases[i] = *prior;
      ++res.skipped;
      progress.case_done(res.cases[i], ++done, res.specs.size(), true);
    } else {
      pending.push_back(i);
    }
  }

  // The solver is prepared only when a case needs it: a resumed study whose cases are all done
  // does not rebuild the surrogate's table.
  if (pending.empty()) return res;
  std::optional<SolverWake> wake;
  if (cfg.wake_field) wake = SolverWake{cfg.wake_field->field, cfg.wake_field->hub_ratio};
  const auto solver = make_solver(cfg.solver_name, cfg.solver_settings, cfg.propeller, wake ? &*wake : nullptr);
  res.solver_tables = solver->tables();

  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  auto worker = [&] {
    while (!failed) {
      const std::size_t k = next++;
      if (k >= pending.size()) return;
      const std::size_t i = pending[k];
      try {
        const CaseSpec& spec = res.specs[i];
        CaseResult r = run_case(cfg, res.waves[spec.wave_index], spec, *solver);
        store.save(r, opt.fingerprint + "/" + spec.id);
        std::lock_guard lock(mu);
        res.cases[i] = std::move(r.summary);
        progress.case_done(res.cases[i], ++done, res.specs.size(), false);
      } catch (...) {
        std::lock_guard lock(mu);
        if (!first_error) first_error = std::current_exception();
        failed = true;
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(pending.size())));
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    // Each case on its own core: a parallel loop inside a case (a panel solve) runs serially.
    for (int j = 0; j < jobs; ++j)
      pool.emplace_back([&] {
        inside_parallel_for() = true;
        worker();
      });
    for (auto& t : pool) t.join();
  }
  if (first_error) std::rethrow_exception(first_error);
  return res;
}

}  // namespace propwave
