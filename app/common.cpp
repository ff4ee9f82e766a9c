#include "commands.hpp"

namespace propwave::app {

void add_format_option(CLI::App& cmd, std::string& format) {
  cmd.add_option("--format", format, "Output format: table (people), csv (spreadsheets), json (programs)")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();
}

void add_set_option(CLI::App& cmd, std::vector<std::string>& overrides) {
  cmd.add_option("--set", overrides,
                 "Override a case-file key, e.g. --set motions.pivot=cg --set 'waves.H_over_lambda=[\"1/60\"]'"
                 " (VALUE in TOML syntax; repeatable)");
}

}  // namespace propwave::app
