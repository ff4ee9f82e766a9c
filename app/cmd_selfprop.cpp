// propwave selfprop CASE.toml: method.md steps 1-4 for every wave case.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "progress.hpp"
#include "propwave/io/case_file.hpp"
#include "propwave/io/results.hpp"
#include "propwave/study/pipeline.hpp"

namespace propwave::app {

Action add_selfprop(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "selfprop",
      "Waves, resistance in waves and the 'ideal' self-propulsion rate n, J for every wave case\n"
      "of a study (method.md steps 1-4). Columns (SI): lambda_L, H_lambda, omega_e [rad/s],\n"
      "T_e [s], zeta_a [m], sigma_aw, R_calm, R_added, R_total, T_req [N], V_A [m/s], J,\n"
      "n [rev/s], KT, KQ, Q [N m].");
  struct Opts {
    std::string file, format = "table";
    std::vector<std::string> overrides;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("case", o->file, "Study case file (TOML)")->required();
  add_format_option(*cmd, o->format);
  add_set_option(*cmd, o->overrides);
  return [o] {
    const StudyConfig cfg = io::read_case_file(o->file, o->overrides, false);
    check_study_wave_lengths(cfg, false);  // seconds a wave length with the panel method
    const auto waves = evaluate_wave_cases(cfg);
    std::cout << io::render(io::selfprop_table(waves), io::parse_output_format(o->format));
    return 0;
  };
}

}  // namespace propwave::app
