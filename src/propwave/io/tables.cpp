#include "propwave/io/tables.hpp"

#include <cmath>

#include "propwave/core/error.hpp"
#include "propwave/io/csv.hpp"

namespace propwave::io {

OpenWaterCurve read_open_water_csv(const std::filesystem::path& path) {
  const CsvTable t = read_csv(path);
  std::vector<double> J = t.column("J"), KT = t.column("KT"), KQ;
  if (t.has_column("KQ")) {
    KQ = t.column("KQ");
  } else if (t.has_column("10KQ")) {
    KQ = t.column("10KQ");
    for (double& q : KQ) q *= 0.1;
  } else {
    (void)t.column_index("KQ");  // throws, naming the file and the header
  }
  for (std::size_t i = 0; i < KQ.size(); ++i)
    if (!(KQ[i] > 0.0) || !(J[i] >= 0.0))
      throw InputError(path.string(), t.where_row(i), "J = " + format_number(J[i]) +
                       ", KQ = " + format_number(KQ[i]), "J >= 0 and KQ > 0");
  // Re-throw the curve's monotonicity errors with the file's line numbers.
  for (std::size_t i = 1; i < J.size(); ++i) {
    if (!(J[i] > J[i - 1]))
      throw InputError(path.string(), t.where_row(i) + ", column 'J'", format_number(J[i]),
                       "J strictly increasing (previous row has " + format_number(J[i - 1]) + ")");
    if (!(KT[i] < KT[i - 1]))
      throw InputError(path.string(), t.where_row(i) + ", column 'KT'", format_number(KT[i]),
                       "KT strictly decreasing with J (previous row has " +
                           format_number(KT[i - 1]) + ")");
  }
  return OpenWaterCurve(std::move(J), std::move(KT), std::move(KQ), path.string());
}

MotionRaoTable read_motion_csv(const std::filesystem::path& path) {
  const CsvTable t = read_csv(path);
  const auto x = t.column("lambda_L"), ha = t.column("heave_amp"), hp = t.column("heave_phase"),
             pa = t.column("pitch_amp"), pp = t.column("pitch_phase");
  std::vector<MotionRao> rows;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0) || ha[i] < 0.0 || pa[i] < 0.0)
      throw InputError(path.string(), t.where_row(i), "lambda_L = " + format_number(x[i]),
                       "lambda_L > 0 and non-negative amplitudes");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw InputError(path.string(), t.where_row(i) + ", column 'lambda_L'", format_number(x[i]),
                       "lambda_L strictly increasing");
    rows.push_back({x[i], ha[i], hp[i], pa[i], pp[i]});
  }
  return MotionRaoTable(std::move(rows), path.string());
}

std::string motion_csv(const std::vector<MotionRao>& rows, const std::vector<double>& omega_e,
                       const std::string& comment) {
  std::string out = "# " + comment + "\n";
  out += "# convention: zeta = zeta_a sin(omega_e t) at the CG; x = x_a sin(omega_e t - phase); "
         "heave up, pitch bow down; heave_amp = z_a/zeta_a, pitch_amp = theta_a/(k zeta_a)\n";
  CsvWriter w({"lambda_L", "omega_e", "heave_amp", "heave_phase", "pitch_amp", "pitch_phase"});
  for (std::size_t i = 0; i < rows.size(); ++i)
    w.row({rows[i].lambda_over_L, omega_e.at(i), rows[i].heave_amp, rows[i].heave_phase,
           rows[i].pitch_amp, rows[i].pitch_phase});
  return out + w.str();
}

SigmaAwTable read_sigma_aw_csv(const std::filesystem::path& path) {
  const CsvTable t = read_csv(path);
  auto x = t.column("lambda_L"), s = t.column("sigma_aw");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0))
      throw InputError(path.string(), t.where_row(i) + ", column 'lambda_L'", format_number(x[i]),
                       "a positive lambda/L");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw InputError(path.string(), t.where_row(i) + ", column 'lambda_L'", format_number(x[i]),
                       "lambda_L strictly increasing");
  }
  return SigmaAwTable(std::move(x), std::move(s), path.string());
}

}  // namespace propwave::io
