#include "progress.hpp"

#include <unistd.h>

#include <fmt/format.h>

namespace propwave::app {

TerminalProgress::TerminalProgress(std::FILE* out, bool quiet)
    : out_(out), tty_(::isatty(::fileno(out)) != 0), quiet_(quiet),
      start_(std::chrono::steady_clock::now()) {}

void TerminalProgress::case_done(const CaseSummary& s, std::size_t done, std::size_t total,
                                 bool skipped) {
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string what = skipped ? "kept (resume)" : fmt::format("{:.2f} s", s.wall_s);
  if (tty_) {
    const int width = 30;
    const int filled = static_cast<int>(width * static_cast<double>(done) / static_cast<double>(total));
    fmt::print(out_, "\r[{}{}] {}/{} {:<40} {:>14} elapsed {:.1f} s", std::string(filled, '#'),
               std::string(width - filled, ' '), done, total, s.id, what, elapsed);
    std::fflush(out_);
  } else {
    fmt::print(out_, "propwave: case {}/{} {} {} (elapsed {:.1f} s)\n", done, total, s.id, what, elapsed);
  }
}

void TerminalProgress::finish() {
  if (tty_ && !quiet_) fmt::print(out_, "\n");
}

}  // namespace propwave::app
