#include "commands.hpp"

namespace propwave::app {

void add_format_option(CLI::App& cmd, std::string& format) {
  cmd.add_option("--format", format, "Output format: table (people), csv (spreadsheets), json (programs)")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();
}

}  // namespace propwave::app
