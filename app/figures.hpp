#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace propwave::app {

struct FigureOutcome {
  std::vector<std::string> files;  // under DIR/figures
  std::string note;                // why there are none, when there are none
};

// Runs tools/figures.py on a study folder. The interpreter is $PROPWAVE_PYTHON, else the one
// found at configure time; the script is $PROPWAVE_FIGURES_SCRIPT, else the source tree's or
// the installed copy. Missing Python/matplotlib is reported in 'note', not as an error.
FigureOutcome make_figures(const std::filesystem::path& dir);

}  // namespace propwave::app
