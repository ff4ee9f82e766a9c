#include "propwave/io/results.hpp"

#include <Eigen/Core>
#include <cmath>
#include <fmt/format.h>
#include <algorithm>
#include <map>
#include <tuple>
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
  // The baseline of a change is the 'none' row of the same wave and the same solver.
  std::map<std::tuple<double, double, std::string>, const CaseSummary*> none;
  for (const auto& c : cases)
    if (c.motion == MotionConfig::none) none[{c.lambda_over_L, c.H_over_lambda, c.solver}] = &c;
  for (const auto& c : cases) {
    double dkt = 0, dkq = 0, deta = 0;
    std::vector<Cell> change;
    auto it = none.find({c.lambda_over_L, c.H_over_lambda, c.solver});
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
  std::vector<std::string> cols{"t", "zeta", "z", "theta", "z_hub", "T", "Q", "KT", "KQ", "Fy", "Fz", "My", "Mz"};
  // A blade solver's per-blade thrust: T_blade_1 is the key blade (at the reference line at t = 0).
  const bool blades = !h.blade_thrust.empty() &&
                      std::all_of(h.blade_thrust.begin(), h.blade_thrust.end(), [&](const auto& b) { return b.size() == h.t.size(); });
  if (blades)
    for (std::size_t b = 0; b < h.blade_thrust.size(); ++b) cols.push_back(fmt::format("T_blade_{}", b + 1));
  CsvWriter w(cols);
  const std::size_t every = static_cast<std::size_t>(std::max(1, cfg.time.output_every));
  for (std::size_t i = 0; i < h.t.size(); i += every) {
    std::vector<double> row{h.t[i], r.zeta[i], r.heave[i], r.pitch[i], r.hub_z[i], T[i], Q[i], T[i] * kt, Q[i] * kq,
                            h.force[i].y(), h.force[i].z(), h.moment[i].y(), h.moment[i].z()};
    if (blades)
      for (const auto& b : h.blade_thrust) row.push_back(b[i]);
    w.row(row);
  }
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

namespace {
std::vector<CaseSummary> concat(std::vector<CaseSummary> a, const std::vector<CaseSummary>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
nlohmann::json cases_json(const std::vector<CaseSummary>& cases) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : cases) out.push_back(case_to_json(c));
  return out;
}
std::string other_file_stem(const CaseSummary& s) { return s.id + "." + s.solver; }
}  // namespace

std::vector<CaseSummary> other_solver_rows(const std::filesystem::path& dir) {
  std::vector<CaseSummary> out;
  const auto folder = dir / "other_solvers";
  if (!std::filesystem::is_directory(folder)) return out;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      out.push_back(case_from_json(nlohmann::json::parse(read_text_file(f))));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(f.string(), "case record", e.what(), "a record written by 'propwave cfd post --into'");
    }
  }
  return out;
}

std::string other_solvers_markdown(const std::vector<CaseSummary>& own,
                                   const std::vector<CaseSummary>& others) {
  if (others.empty()) return "";
  std::map<std::string, const CaseSummary*> by_id;
  for (const auto& c : own) by_id[c.id] = &c;
  const std::vector<CaseSummary> all = concat(own, others);
  auto change = [&](const CaseSummary& c) -> std::string {  // K_T change against the same solver's 'none'
    for (const auto& b : all)
      if (b.motion == MotionConfig::none && b.solver == c.solver && b.lambda_over_L == c.lambda_over_L &&
          b.H_over_lambda == c.H_over_lambda)
        return fmt::format("{:+.3f} %", 100.0 * (c.KT_mean / b.KT_mean - 1.0));
    return "-";
  };
  std::string md = std::string(other_solvers_marker) + "\n## Other solvers on the study's cases\n\n"
                   "Rows merged by `propwave cfd post --into` (files: `other_solvers/<case>.<solver>.json`, "
                   "`timeseries/<case>.<solver>.csv`; also in `summary.csv`). Changes are against the "
                   "same solver's case without motion, where that solver has one.\n\n"
                   "| case | solver | J | K_T | 10K_Q | eta | K_T change | F_z amplitude [N] | study's solver | K_T | 10K_Q | eta | K_T change |\n"
                   "|---|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|\n";
  for (const auto& c : others) {
    md += fmt::format("| {} | {} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {} | {:.3g} |", c.id, c.solver, c.J,
                      c.KT_mean, 10 * c.KQ_mean, c.eta_mean, change(c), c.Fz_amp_enc_N);
    auto it = by_id.find(c.id);
    if (it == by_id.end()) {
      md += " (no such case) | | | | |\n";
    } else {
      const CaseSummary& b = *it->second;
      md += fmt::format(" {} | {:.4f} | {:.4f} | {:.4f} | {} |\n", b.solver, b.KT_mean, 10 * b.KQ_mean,
                        b.eta_mean, change(b));
    }
  }
  return md + "\n";
}

void write_study_tables(const std::filesystem::path& dir, const StudyConfig& cfg,
                        const StudyResult& res, const nlohmann::json& inputs,
                        const std::vector<CaseSummary>& others) {
  const ResultTable summary = summary_table(concat(res.cases, others));
  write_file_atomic(dir / "summary.csv", render(summary, OutputFormat::csv));
  write_file_atomic(dir / "selfprop.csv", render(selfprop_table(res.waves), OutputFormat::csv));
  write_file_atomic(dir / "openwater.csv", render(open_water_table(cfg.propeller.open_water), OutputFormat::csv));
  for (const SolverTable& st : res.solver_tables) {
    ResultTable t;
    t.columns = st.columns;
    for (const auto& row : st.rows) t.add(std::vector<Cell>(row.begin(), row.end()));
    write_file_atomic(dir / (st.name + ".csv"), render(t, OutputFormat::csv));
  }
  const nlohmann::json j{{"summary", summary.to_json()},
                         {"cases", cases_json(res.cases)},
                         {"other_solvers", cases_json(others)},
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

std::vector<std::string> merge_other_solver_row(const std::filesystem::path& dir, const CaseResult& r,
                                                const StudyConfig& cfg) {
  const auto json_path = dir / "summary.json";
  if (!std::filesystem::exists(json_path))
    throw InputError(dir.string(), "summary.json", "missing", "a study folder written by 'propwave run'");
  nlohmann::json j;
  std::vector<CaseSummary> own;
  try {
    j = nlohmann::json::parse(read_text_file(json_path));
    for (const auto& c : j.at("cases")) own.push_back(case_from_json(c));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(json_path.string(), "cases", e.what(), "a summary.json written by 'propwave run'");
  }
  std::vector<std::string> notes;
  const auto same = std::find_if(own.begin(), own.end(), [&](const CaseSummary& c) { return c.id == r.summary.id; });
  if (same == own.end())
    notes.push_back(fmt::format("the study in {} has no case {}: the row is kept without a comparison", dir.string(), r.summary.id));
  else if (std::abs(same->J - r.summary.J) > 1e-6 * std::max(1.0, same->J) ||
           std::abs(same->n_rps - r.summary.n_rps) > 1e-6 * std::max(1.0, same->n_rps))
    notes.push_back(fmt::format("case {}: J {:.5f}, n {:.5f} rev/s here against J {:.5f}, n {:.5f} rev/s in the study "
                                "(different inputs): compare with care", r.summary.id, r.summary.J, r.summary.n_rps, same->J, same->n_rps));
  // Time series first, then the record (as DirectoryCaseStore::save), then the tables.
  write_file_atomic(dir / "timeseries" / (other_file_stem(r.summary) + ".csv"), timeseries_csv(r, cfg));
  write_file_atomic(dir / "other_solvers" / (other_file_stem(r.summary) + ".json"),
                    case_to_json(r.summary).dump(2) + "\n");
  const std::vector<CaseSummary> others = other_solver_rows(dir);
  const ResultTable summary = summary_table(concat(own, others));
  write_file_atomic(dir / "summary.csv", render(summary, OutputFormat::csv));
  j["summary"] = summary.to_json();
  j["other_solvers"] = cases_json(others);
  write_file_atomic(json_path, j.dump(2) + "\n");
  const auto report = dir / "report.md";
  if (std::filesystem::exists(report)) {
    std::string md = read_text_file(report);
    const auto at = md.find(other_solvers_marker);
    if (at != std::string::npos) md.erase(at);
    write_file_atomic(report, md + other_solvers_markdown(own, others));
  }
  return notes;
}

}  // namespace propwave::io
