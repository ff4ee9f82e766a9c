#pragma once
// Progress of a study: a bar on a terminal, plain lines in a log.
#include <chrono>
#include <cstdio>
#include <string>

#include "propwave/study/runner.hpp"

namespace propwave::app {

class TerminalProgress final : public ProgressSink {
 public:
  TerminalProgress(std::FILE* out, bool quiet);
  void case_done(const CaseSummary& s, std::size_t done, std::size_t total, bool skipped) override;
  void finish();

 private:
  std::FILE* out_;
  bool tty_, quiet_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace propwave::app
