#pragma once
// Transfer-function tables of a study's motion source over a lambda/L range, for the rao
// command and the report.
#include <string>
#include <vector>

#include "propwave/io/result_table.hpp"
#include "propwave/study/config.hpp"

namespace propwave::io {

// "0.6:2.0:0.05" (inclusive) or "1.0,1.15,1.3"; InputError naming --lambda-over-L otherwise.
std::vector<double> parse_lambda_range(const std::string& text);

// Columns lambda_L, omega_e, heave_amp, heave_phase, pitch_amp, pitch_phase, prop_heave_amp,
// prop_heave_phase; with sigma: sigma_aw (the case's source), then sigma_aw_<method> for
// each method the case can evaluate (gerritsma_beukelman with a hull, liu_papanikolaou).
ResultTable transfer_function_table(const StudyConfig& cfg, const std::vector<double>& lambda_over_L,
                                    bool sigma);

}  // namespace propwave::io
