#pragma once
// Progress of a study, or of any long loop: a bar on a terminal, plain lines in a log.
#include <chrono>
#include <cstdio>
#include <string>

#include "propwave/io/transfer_functions.hpp"
#include "propwave/study/config.hpp"
#include "propwave/study/runner.hpp"

namespace propwave::app {

class TerminalProgress final : public ProgressSink {
 public:
  TerminalProgress(std::FILE* out, bool quiet);
  void case_done(const CaseSummary& s, std::size_t done, std::size_t total, bool skipped) override;
  // One item of 'total' done: 'kind' names the items ("case", "wave length"), 'item' this one,
  // 'detail' what it took.
  void step(const std::string& kind, std::size_t done, std::size_t total, const std::string& item,
            const std::string& detail);
  void finish();

 private:
  std::FILE* out_;
  bool tty_, quiet_, bar_open_ = false;
  std::chrono::steady_clock::time_point start_;
};

// Rows of a transfer-function or coefficient table reported to 'p' as "<kind> i/n <label>
// <value>", with the time the row took. Empty (no progress) unless the case's motion source
// is the panel method, the one that takes seconds a row.
io::RowProgress row_progress(TerminalProgress& p, const StudyConfig& cfg, const std::string& kind,
                             const std::string& label);

// io::check_study_wave_lengths with "study wave length i/n" progress on stderr (shown for the
// panel method only, unless quiet): what run, selfprop and cfd setup do after reading a case
// with the check off.
void check_study_wave_lengths(const StudyConfig& cfg, bool quiet);

}  // namespace propwave::app
