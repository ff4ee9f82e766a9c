#include "figures.hpp"

#include <algorithm>
#include <cstdlib>

namespace propwave::app {
namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

}  // namespace

FigureOutcome make_figures(const std::filesystem::path& dir) {
  FigureOutcome out;
  const std::string python = env_or("PROPWAVE_PYTHON", PROPWAVE_DEFAULT_PYTHON);
  std::filesystem::path script = env_or("PROPWAVE_FIGURES_SCRIPT", "");
  if (script.empty()) {
    for (const std::filesystem::path& p :
         {std::filesystem::path(PROPWAVE_SOURCE_DIR) / "tools/figures.py",
          std::filesystem::path("/usr/local/share/propwave/figures.py"),
          std::filesystem::path("/usr/share/propwave/figures.py")})
      if (std::filesystem::exists(p)) {
        script = p;
        break;
      }
  }
  if (python.empty() || script.empty()) {
    out.note = "No figures: no Python with matplotlib was found (set PROPWAVE_PYTHON).";
    return out;
  }
  const std::string cmd = quote(python) + " " + quote(script.string()) + " " +
                          quote(dir.string()) + " > " + quote((dir / "figures.log").string()) +
                          " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    out.note = "Figures failed; see figures.log in the output folder.";
  }
  const auto fig_dir = dir / "figures";
  if (std::filesystem::exists(fig_dir))
    for (const auto& e : std::filesystem::directory_iterator(fig_dir))
      if (e.path().extension() == ".png") out.files.push_back(e.path().filename().string());
  std::sort(out.files.begin(), out.files.end());
  return out;
}

}  // namespace propwave::app
