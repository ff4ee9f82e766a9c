// propwave verify S1 S2 S3 --ratio r --order P_est: Stern et al. (2001) verification.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "propwave/analysis/verification.hpp"
#include "propwave/io/result_table.hpp"

namespace propwave::app {

Action add_verify(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "verify",
      "Grid or time-step verification of three solutions by the Stern et al. (2001) / ITTC\n"
      "procedure (method.md step 8): S1 coarse, S2 medium, S3 fine with refinement ratio r.\n"
      "Prints eps21, eps32, R, P, C, the Richardson error estimate of S3 and the uncertainty U.");
  struct Opts {
    std::vector<double> s;
    double r = 0, p_est = 2.0;
    std::string format = "table";
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("solutions", o->s, "S1 (coarse) S2 S3 (fine)")->required()->expected(3);
  cmd->add_option("--ratio,-r", o->r, "Refinement ratio r > 1 (e.g. 1.31 for grids, 2 for time steps)")
      ->required();
  cmd->add_option("--order", o->p_est, "Theoretical order P_est (2 for grids, 1 for time steps)")
      ->capture_default_str();
  add_format_option(*cmd, o->format);
  return [o] {
    const VerificationResult v = stern_verification(o->s[0], o->s[1], o->s[2], o->r, o->p_est);
    io::ResultTable t;
    t.columns = {"S1", "S2", "S3", "r", "P_est", "eps21", "eps32", "R", "convergence", "P", "C",
                 "delta_RE", "U", "U_pct", "U_corrected", "S_corrected"};
    auto num = [](double x) -> io::Cell {
      if (std::isfinite(x)) return x;
      return std::string("n/a");
    };
    t.add({o->s[0], o->s[1], o->s[2], o->r, o->p_est, v.eps21, v.eps32, num(v.R),
           to_string(v.convergence), num(v.P), num(v.C), num(v.delta_RE), num(v.uncertainty),
           num(v.uncertainty_percent), num(v.uncertainty_corrected), num(v.corrected_value)});
    std::cout << io::render(t, io::parse_output_format(o->format));
    return v.convergence == Convergence::divergent ? 3 : 0;
  };
}

}  // namespace propwave::app
