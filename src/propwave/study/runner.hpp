#pragma once
// Runs every case of a study's matrix (wave length x steepness x motion configuration),
// several at once, skipping cases a store already holds (resume). Storage and progress
// reporting are the caller's: the runner only computes and hands results over.
#include <optional>
#include <string>
#include <vector>

#include "propwave/study/pipeline.hpp"

namespace propwave {

class CaseStore {
 public:
  virtual ~CaseStore() = default;
  // A finished case with this fingerprint, if the store holds one.
  virtual std::optional<CaseSummary> finished(const CaseSpec& spec,
                                              const std::string& fingerprint) const = 0;
  // Called from worker threads; must be safe to call concurrently for different cases.
  virtual void save(const CaseResult& result, const std::string& fingerprint) = 0;
};

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  // Called under the runner's lock, one call at a time.
  virtual void case_done(const CaseSummary& summary, std::size_t done, std::size_t total,
                         bool skipped) = 0;
};

struct RunOptions {
  int jobs = 1;
  bool resume = false;
  std::string fingerprint;  // of the resolved inputs; a stored case must match it to be reused
};

struct StudyResult {
  std::vector<WaveCase> waves;
  std::vector<CaseSpec> specs;
  std::vector<CaseSummary> cases;  // in matrix order
  std::size_t skipped = 0;
  std::vector<SolverTable> solver_tables;  // what the solver prepared (none when it was not built)
};

// Throws the first error any case raised (after the running cases stop).
StudyResult run_study(const StudyConfig& cfg, const RunOptions& opt, CaseStore& store,
                      ProgressSink& progress);

}  // namespace propwave
