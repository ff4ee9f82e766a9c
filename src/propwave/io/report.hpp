#pragma once
// DIR/report.md: the study's inputs, operating points, results and figures, in Markdown.
#include <filesystem>
#include <string>
#include <vector>

#include "propwave/study/runner.hpp"

namespace propwave::io {

// figures: file names under DIR/figures/ that exist (the report links only those).
std::string report_markdown(const StudyConfig& cfg, const StudyResult& res,
                            const std::vector<std::string>& figures,
                            const std::string& figure_note);

}  // namespace propwave::io
