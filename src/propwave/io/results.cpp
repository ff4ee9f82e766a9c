#include "propwave/io/results.hpp"

#include <Eigen/Core>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <toml++/toml.h>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/io/csv.hpp"
#include "propwave/io/files.hpp"
#include "propwave/version.hpp"

namespace propwave::io {

ResultTable selfprop_table(const std::vector<WaveCase>& waves) {
  ResultTable t;
  t.columns = {"lambda_L", "H_lambda", "omega_e", "T_e", "zeta_a", "sigma_aw", "R_calm", "R_added",
               "R_total", "T_req", "V_A", "J", "n", "KT", "KQ", "Q"};
  for (const auto& w : waves)
    t.add({w.lambda_over_L, w.H_over_lambda, w.wave.omega_e, w.wave.encounter_period_s,
           w.wave.amplitude_m, w.resistance.sigma_aw, w.resistance.calm_N, w.resistance.added_N,
           w.resistance.total_N, w.operating.thrust_required_N, w.operating.advance_speed_mps,
           w.operating.J, w.operating.n_rps, w.operating.KT, w.operating.KQ, w.operating.torque_Nm});
  return t;
}

ResultTable summary_table(const std::vector<CaseSummary>& cases) {
  ResultTable t;
  t.columns = {"case", "lambda_L", "H_lambda", "motion", "solver", "J", "n", "omega_e",
               "heave_amp_m", "pitch_amp_deg", "hub_heave_amp_m",
               "KT_mean", "KQ_mean", "eta_mean", "T_mean_N", "Q_mean_Nm",
               "KT_amp_enc", "KQ_amp_enc", "KT_phase_enc", "KQ_phase_enc", "KT_amp_2enc",
               "KQ_amp_2enc", "KT_amp_blade", "KQ_amp_blade", "Fy_mean_N", "Fz_mean_N",
               "Fz_amp_enc_N", "KT_change_pct", "KQ_change_pct", "eta_change_pct", "wall_s"};
  std::map<std::pair<double, double>, const CaseSummary*> none;
  for (const auto& c : cases)
    if (c.motion == MotionConfig::none) none[{c.lambda_over_L, c.H_over_lambda}] = &c;
  for (const auto& c : cases) {
    double dkt = 0, dkq = 0, deta = 0;
    std::vector<Cell> change;
    auto it = none.find({c.lambda_over_L, c.H_over_lambda});
    if (it != none.end()) {
      const CaseSummary& b = *it->second;
      dkt = 100.0 * (c.KT_mean / b.KT_mean - 1.0);
      dkq = 100.0 * (c.KQ_mean / b.KQ_mean - 1.0);
      deta = 100.0 * (c.eta_mean / b.eta_mean - 1.0);
      change = {dkt, dkq, deta};
    } else {
      change = {std::string(), std::string(), std::string()};
    }
    std::vector<Cell> row{c.id, c.lambda_over_L, c.H_over_lambda, to_string(c.motion), c.solver,
                          c.J, c.n_rps, c.omega_e, c.heave_amp_m, c.pitch_amp_rad * 180.0 / pi,
                          c.hub_heave_amp_m, c.KT_mean, c.KQ_mean, c.eta_mean, c.T_mean_N,
                          c.Q_mean_Nm, c.KT_amp_enc, c.KQ_amp_enc, c.KT_phase_enc, c.KQ_phase_enc,
                          c.KT_amp_2enc, c.KQ_amp_2enc, c.KT_amp_blade, c.KQ_amp_blade,
                          c.Fy_mean_N, c.Fz_mean_N, c.Fz_amp_enc_N};
    row.insert(row.end(), change.begin(), change.end());
    row.push_back(c.wall_s);
    t.add(std::move(row));
  }
  return t;
}

ResultTable open_water_table(const OpenWaterCurve& curve) {
  ResultTable t;
  t.columns = {"J", "KT", "KQ", "eta0"};
  for (std::size_t i = 0; i < curve.J().size(); ++i) {
    const double J = curve.J()[i];
    t.add({J, curve.KT_points()[i], curve.KQ_points()[i], curve.eta0(J)});
  }
  return t;
}

nlohmann::json case_to_json(const CaseSummary& s) {
  return {{"id", s.id}, {"lambda_L", s.lambda_over_L}, {"H_lambda", s.H_over_lambda},
          {"motion", to_string(s.motion)}, {"solver", s.solver}, {"J", s.J}, {"n", s.n_rps},
          {"V_A", s.advance_speed_mps}, {"omega_e", s.omega_e}, {"T_e", s.encounter_period_s},
          {"zeta_a", s.zeta_a_m}, {"heave_amp_m", s.heave_amp_m}, {"pitch_amp_rad", s.pitch_amp_rad},
          {"heave_phase_rad", s.heave_phase_rad}, {"pitch_phase_rad", s.pitch_phase_rad},
          {"hub_heave_amp_m", s.hub_heave_amp_m}, {"KT_mean", s.KT_mean}, {"KQ_mean", s.KQ_mean},
          {"eta_mean", s.eta_mean}, {"T_mean_N", s.T_mean_N}, {"Q_mean_Nm", s.Q_mean_Nm},
          {"KT_amp_enc", s.KT_amp_enc}, {"KQ_amp_enc", s.KQ_amp_enc},
          {"KT_phase_enc", s.KT_phase_enc}, {"KQ_phase_enc", s.KQ_phase_enc},
          {"KT_amp_2enc", s.KT_amp_2enc}, {"KQ_amp_2enc", s.KQ_amp_2enc},
          {"KT_amp_blade", s.KT_amp_blade}, {"KQ_amp_blade", s.KQ_amp_blade},
          {"Fy_mean_N", s.Fy_mean_N}, {"Fz_mean_N", s.Fz_mean_N}, {"Fz_amp_enc_N", s.Fz_amp_enc_N},
          {"wall_s", s.wall_s}, {"warnings", s.warnings}};
}

CaseSummary case_from_json(const nlohmann::json& j) {
  CaseSummary s;
  s.id = j.at("id").get<std::string>();
  s.lambda_over_L = j.at("lambda_L");
  s.H_over_lambda = j.at("H_lambda");
  auto m = parse_motion_config(j.at("motion").get<std::string>());
  if (!m) throw Error("case record: unknown motion");
  s.motion = *m;
  s.solver = j.at("solver");
  s.J = j.at("J"); s.n_rps = j.at("n"); s.advance_speed_mps = j.at("V_A");
  s.omega_e = j.at("omega_e"); s.encounter_period_s = j.at("T_e"); s.zeta_a_m = j.at("zeta_a");
  s.heave_amp_m = j.at("heave_amp_m"); s.pitch_amp_rad = j.at("pitch_amp_rad");
  s.heave_phase_rad = j.at("heave_phase_rad"); s.pitch_phase_rad = j.at("pitch_phase_rad");
  s.hub_heave_amp_m = j.at("hub_heave_amp_m");
  s.KT_mean = j.at("KT_mean"); s.KQ_mean = j.at("KQ_mean"); s.eta_mean = j.at("eta_mean");
  s.T_mean_N = j.at("T_mean_N"); s.Q_mean_Nm = j.at("Q_mean_Nm");
  s.KT_amp_enc = j.at("KT_amp_enc"); s.KQ_amp_enc = j.at("KQ_amp_enc");
  s.KT_phase_enc = j.at("KT_phase_enc"); s.KQ_phase_enc = j.at("KQ_phase_enc");
  s.KT_amp_2enc = j.at("KT_amp_2enc"); s.KQ_amp_2enc = j.at("KQ_amp_2enc");
  s.KT_amp_blade = j.at("KT_amp_blade"); s.KQ_amp_blade = j.at("KQ_amp_blade");
  s.Fy_mean_N = j.at("Fy_mean_N"); s.Fz_mean_N = j.at("Fz_mean_N");
  s.Fz_amp_enc_N = j.at("Fz_amp_enc_N"); s.wall_s = j.at("wall_s");
  s.warnings = j.at("warnings").get<std::vector<std::string>>();
  return s;
}

std::string timeseries_csv(const CaseResult& r, const StudyConfig& cfg) {
  const auto& h = r.history;
  const double n = r.summary.n_rps, D = cfg.propeller.diameter_m, rho = cfg.water.density_kgpm3;
  const double kt = 1.0 / (rho * n * n * std::pow(D, 4)), kq = kt / D;
  const auto T = h.thrust(), Q = h.torque(cfg.propeller.sense);
  std::string out = fmt::format(
      "# case {}; solver {}; n = {:.10g} rev/s, D = {:.10g} m, rho = {:.10g} kg/m^3, J = {:.10g}\n"
      "# ship frame z up, pitch theta bow down [rad]; forces on the propeller in the shaft frame\n",
      r.summary.id, r.summary.solver, n, D, rho, r.summary.J);
  CsvWriter w({"t", "zeta", "z", "theta", "z_hub", "T", "Q", "KT", "KQ", "Fy", "Fz", "My", "Mz"});
  const std::size_t every = static_cast<std::size_t>(std::max(1, cfg.time.output_every));
  for (std::size_t i = 0; i < h.t.size(); i += every)
    w.row({h.t[i], r.zeta[i], r.heave[i], r.pitch[i], r.hub_z[i], T[i], Q[i], T[i] * kt, Q[i] * kq,
           h.force[i].y(), h.force[i].z(), h.moment[i].y(), h.moment[i].z()});
  return out + w.str();
}

DirectoryCaseStore::DirectoryCaseStore(std::filesystem::path dir, const StudyConfig& cfg)
    : dir_(std::move(dir)), cfg_(cfg) {}

std::optional<CaseSummary> DirectoryCaseStore::finished(const CaseSpec& spec,
                                                        const std::string& fp) const {
  const auto path = dir_ / "cases" / (spec.id + ".json");
  if (!std::filesystem::exists(path) ||
      !std::filesystem::exists(dir_ / "timeseries" / (spec.id + ".csv")))
    return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(read_text_file(path));
    if (j.at("fingerprint").get<std::string>() != fp) return std::nullopt;
    return case_from_json(j.at("summary"));
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable or stale record: run the case again
  }
}

void DirectoryCaseStore::save(const CaseResult& r, const std::string& fp) {
  // Time series first: a case record exists only when everything it points to does.
  write_file_atomic(dir_ / "timeseries" / (r.summary.id + ".csv"), timeseries_csv(r, cfg_));
  const nlohmann::json j{{"fingerprint", fp}, {"summary", case_to_json(r.summary)}};
  write_file_atomic(dir_ / "cases" / (r.summary.id + ".json"), j.dump(2) + "\n");
}

nlohmann::json versions_json() {
  return {{"propwave", PROPWAVE_VERSION},
          {"git", PROPWAVE_GIT_DESCRIBE},
          {"compiler", PROPWAVE_COMPILER},
          {"eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
          {"tomlplusplus", fmt::format("{}.{}.{}", TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH)},
          {"nlohmann_json", fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)},
          {"fmt", FMT_VERSION}};
}

void write_study_tables(const std::filesystem::path& dir, const StudyConfig& cfg,
                        const StudyResult& res, const nlohmann::json& inputs) {
  const ResultTable summary = summary_table(res.cases);
  write_file_atomic(dir / "summary.csv", render(summary, OutputFormat::csv));
  write_file_atomic(dir / "selfprop.csv", render(selfprop_table(res.waves), OutputFormat::csv));
  write_file_atomic(dir / "openwater.csv", render(open_water_table(cfg.propeller.open_water), OutputFormat::csv));
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : res.cases) cases.push_back(case_to_json(c));
  const nlohmann::json j{{"summary", summary.to_json()},
                         {"cases", cases},
                         {"selfprop", selfprop_table(res.waves).to_json()},
                         {"inputs", inputs},
                         {"versions", versions_json()},
                         {"conventions",
                          {{"frame", "ship frame: x forward, y port, z up; origin at the CG's longitudinal position on the calm waterline"},
                           {"wave", "zeta(t) = zeta_a sin(omega_e t) at the CG"},
                           {"motions", "x(t) = x_a sin(omega_e t - phase); heave up, pitch bow down"},
                           {"coefficients", "KT = T/(rho n^2 D^4), KQ = Q/(rho n^2 D^5), eta = J KT/(2 pi KQ) with the nominal J"}}}};
  write_file_atomic(dir / "summary.json", j.dump(2) + "\n");
}

}  // namespace propwave::io
