#include "propwave/study/pipeline.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"

namespace propwave {

std::string to_string(MotionConfig m) {
  switch (m) {
    case MotionConfig::none: return "none";
    case MotionConfig::heave: return "heave";
    case MotionConfig::pitch: return "pitch";
    case MotionConfig::heave_pitch: return "heave+pitch";
  }
  return "?";
}

std::optional<MotionConfig> parse_motion_config(const std::string& s) {
  if (s == "none") return MotionConfig::none;
  if (s == "heave") return MotionConfig::heave;
  if (s == "pitch") return MotionConfig::pitch;
  if (s == "heave+pitch" || s == "pitch+heave" || s == "heave_pitch") return MotionConfig::heave_pitch;
  return std::nullopt;
}

std::string to_string(PhaseSign p) { return p == PhaseSign::lag ? "lag" : "printed"; }

double Ship::froude() const { return speed_mps / std::sqrt(standard_gravity * lpp_m); }

WaveCase evaluate_wave_case(const StudyConfig& cfg, double lol, double hol) {
  WaveCase wc;
  wc.lambda_over_L = lol;
  wc.H_over_lambda = hol;
  const double lambda = lol * cfg.ship.lpp_m;
  wc.wave = head_wave(lambda, hol * lambda, cfg.ship.speed_mps, cfg.water.gravity_mps2);
  wc.rao = cfg.motions->at(lol);
  const double sigma = cfg.added_resistance->sigma_aw(lol);
  wc.resistance = resistance_in_waves(cfg.calm_resistance_N, sigma, cfg.water, wc.wave,
                                      cfg.ship.beam_m, cfg.ship.lpp_m);
  SelfPropulsionInput in;
  in.resistance_N = wc.resistance.total_N;
  in.thrust_deduction = cfg.thrust_deduction;
  in.wake_fraction = cfg.wake_fraction;
  in.ship_speed_mps = cfg.ship.speed_mps;
  in.diameter_m = cfg.propeller.diameter_m;
  in.density_kgpm3 = cfg.water.density_kgpm3;
  wc.operating = solve_self_propulsion(cfg.propeller.open_water, in);
  return wc;
}

std::vector<WaveCase> evaluate_wave_cases(const StudyConfig& cfg) {
  std::vector<WaveCase> out;
  for (double lol : cfg.lambda_over_L)
    for (double hol : cfg.H_over_lambda) out.push_back(evaluate_wave_case(cfg, lol, hol));
  return out;
}

namespace {
std::string steepness_label(double hol) {
  const double inv = 1.0 / hol;
  char buf[32];
  if (std::abs(inv - std::round(inv)) < 1e-6 * inv)
    std::snprintf(buf, sizeof buf, "1-%.0f", std::round(inv));
  else
    std::snprintf(buf, sizeof buf, "%.5g", hol);
  return buf;
}
}  // namespace

std::string case_id(double lol, double hol, MotionConfig m) {
  std::string motion = to_string(m);
  for (auto& c : motion)
    if (c == '+') c = '_';
  char buf[96];
  std::snprintf(buf, sizeof buf, "lam%.3f_H%s_%s", lol, steepness_label(hol).c_str(),
                motion.c_str());
  return buf;
}

std::vector<CaseSpec> expand_matrix(const StudyConfig& cfg, const std::vector<WaveCase>& waves) {
  std::vector<CaseSpec> out;
  for (std::size_t i = 0; i < waves.size(); ++i)
    for (MotionConfig m : cfg.configurations)
      out.push_back({case_id(waves[i].lambda_over_L, waves[i].H_over_lambda, m), i, m});
  return out;
}

PropellerMotionSpec motion_spec(const StudyConfig& cfg, const WaveCase& wc, MotionConfig m) {
  PropellerMotionSpec s;
  s.hub_position = cfg.hub_position;
  s.cg_position = cfg.ship.cg_position();
  s.pivot = cfg.pivot;
  s.n_rps = wc.operating.n_rps;
  s.sense = cfg.propeller.sense;
  const bool heave = m == MotionConfig::heave || m == MotionConfig::heave_pitch;
  const bool pitch = m == MotionConfig::pitch || m == MotionConfig::heave_pitch;
  // method.md step 5: A_h = (z_a/zeta_a) zeta_a, theta_p = (theta_a/(k zeta_a)) k zeta_a.
  const double sign = cfg.phase_sign == PhaseSign::lag ? 1.0 : -1.0;
  s.heave.omega = s.pitch.omega = wc.wave.omega_e;
  s.heave.amplitude = heave ? wc.rao.heave_amp * wc.wave.amplitude_m : 0.0;
  s.heave.phase = sign * wc.rao.heave_phase;
  s.pitch.amplitude = pitch ? wc.rao.pitch_amp * wc.wave.wave_number * wc.wave.amplitude_m : 0.0;
  s.pitch.phase = sign * wc.rao.pitch_phase;
  return s;
}

TimeGrid time_grid(const StudyConfig& cfg, const WaveCase& wc) {
  TimeGrid g;
  g.t_end_s = (cfg.time.startup_periods + cfg.time.encounter_periods) * wc.wave.encounter_period_s;
  g.dt_s = cfg.time.degrees_per_step / (360.0 * wc.operating.n_rps);
  return g;
}

AnalysisWindow analysis_window(const StudyConfig& cfg, const WaveCase& wc) {
  const double Te = wc.wave.encounter_period_s;
  return {cfg.time.startup_periods * Te,
          (cfg.time.startup_periods + cfg.time.encounter_periods) * Te};
}

CaseResult run_case(const StudyConfig& cfg, const WaveCase& wc, const CaseSpec& spec,
                    const PropellerSolver& solver) {
  const auto t0 = std::chrono::steady_clock::now();
  const PropellerKinematics kin(motion_spec(cfg, wc, spec.motion));
  std::optional<RegularWave> orbital;
  if (cfg.orbital_inflow) orbital = wc.wave;
  const double VA = wc.operating.advance_speed_mps;
  const StreamWithWaves stream(VA, orbital);
  std::optional<HullWakeStream> hull_wake;
  if (cfg.wake_field) {
    const WakeFieldConfig& w = *cfg.wake_field;
    hull_wake.emplace(w.field, wake_reference_speed(*w.field, w.scaling, VA, cfg.ship.speed_mps, w.hub_ratio), VA,
                      0.5 * cfg.propeller.diameter_m, w.hub_ratio, kin, orbital);
  }
  const InflowField& inflow = hull_wake ? static_cast<const InflowField&>(*hull_wake) : stream;
  const SolverRequest rq{cfg.propeller, kin, inflow, cfg.water, wc.operating.n_rps, VA, time_grid(cfg, wc)};
  CaseResult r = summarize_case(cfg, wc, spec, solver.run(rq), solver.name());
  r.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

CaseResult summarize_case(const StudyConfig& cfg, const WaveCase& wc, const CaseSpec& spec,
                          SolverResult sr, const std::string& solver_name,
                          std::optional<AnalysisWindow> window) {
  const PropellerKinematics kin(motion_spec(cfg, wc, spec.motion));
  CaseResult r;
  r.history = std::move(sr.history);
  const auto& h = r.history;
  for (double t : h.t) {
    const PropellerState st = kin.at(t);
    r.zeta.push_back(wave_elevation(wc.wave, 0.0, t));
    r.heave.push_back(st.heave_m);
    r.pitch.push_back(st.pitch_rad);
    r.hub_z.push_back(st.hub.z() - cfg.hub_position.z());
  }
  const double n = wc.operating.n_rps, D = cfg.propeller.diameter_m, rho = cfg.water.density_kgpm3;
  const double kt_scale = 1.0 / (rho * n * n * std::pow(D, 4));
  const double kq_scale = 1.0 / (rho * n * n * std::pow(D, 5));
  const std::vector<double> T = h.thrust(), Q = h.torque(cfg.propeller.sense);
  const AnalysisWindow win = window.value_or(analysis_window(cfg, wc));
  const double w_e = wc.wave.omega_e, w_b = two_pi * cfg.propeller.blades * n;
  // A window shorter than an encounter period cannot tell the encounter harmonics from the
  // mean (short CFD runs): they are fitted at the blade rate only and reported as 0.
  const bool encounter_resolved = w_e * (win.t_end_s - win.t_start_s) >= two_pi * (1 - 1e-9);
  if (!encounter_resolved)
    sr.warnings.push_back("analysis window shorter than an encounter period: encounter harmonics not computed (0)");
  // The blade rate first; then the encounter rate's first four harmonics: the third and fourth
  // are not reported, but left out of the fit they would leak into the blade rate's, which is
  // not a whole number of them (the quasi-steady heave-and-pitch thrust, whose cos(theta) and
  // z' sin(theta) carry 4 omega_e, put 2e-9 of its mean there).
  const std::vector<double> omegas =
      encounter_resolved ? std::vector<double>{w_b, w_e, 2 * w_e, 3 * w_e, 4 * w_e} : std::vector<double>{w_b};
  const HarmonicFit fT = fit_harmonics(h.t, T, win, omegas);
  const HarmonicFit fQ = fit_harmonics(h.t, Q, win, omegas);
  std::vector<double> Fy, Fz;
  for (const auto& f : h.force) {
    Fy.push_back(f.y());
    Fz.push_back(f.z());
  }
  const HarmonicFit fFz = fit_harmonics(h.t, Fz, win, {encounter_resolved ? w_e : w_b});

  CaseSummary& s = r.summary;
  s.id = spec.id;
  s.lambda_over_L = wc.lambda_over_L;
  s.H_over_lambda = wc.H_over_lambda;
  s.motion = spec.motion;
  s.solver = solver_name;
  s.J = wc.operating.J;
  s.n_rps = n;
  s.advance_speed_mps = wc.operating.advance_speed_mps;
  s.omega_e = w_e;
  s.encounter_period_s = wc.wave.encounter_period_s;
  s.zeta_a_m = wc.wave.amplitude_m;
  s.heave_amp_m = kin.spec().heave.amplitude;
  s.pitch_amp_rad = kin.spec().pitch.amplitude;
  s.heave_phase_rad = kin.spec().heave.phase;
  s.pitch_phase_rad = kin.spec().pitch.phase;
  s.hub_heave_amp_m = kin.spec().heave.amplitude;
  if (encounter_resolved) s.hub_heave_amp_m = fit_harmonics(h.t, r.hub_z, win, {w_e}).components[0].amplitude;
  s.T_mean_N = window_mean(h.t, T, win);
  s.Q_mean_Nm = window_mean(h.t, Q, win);
  s.KT_mean = s.T_mean_N * kt_scale;
  s.KQ_mean = s.Q_mean_Nm * kq_scale;
  s.eta_mean = s.J * s.KT_mean / (two_pi * s.KQ_mean);  // method.md step 6, nominal J
  if (encounter_resolved) {
    s.KT_amp_enc = fT.components[1].amplitude * kt_scale;
    s.KQ_amp_enc = fQ.components[1].amplitude * kq_scale;
    s.KT_phase_enc = fT.components[1].phase_lag;
    s.KQ_phase_enc = fQ.components[1].phase_lag;
    s.KT_amp_2enc = fT.components[2].amplitude * kt_scale;
    s.KQ_amp_2enc = fQ.components[2].amplitude * kq_scale;
  }
  s.KT_amp_blade = fT.components[0].amplitude * kt_scale;
  s.KQ_amp_blade = fQ.components[0].amplitude * kq_scale;
  s.Fy_mean_N = window_mean(h.t, Fy, win);
  s.Fz_mean_N = window_mean(h.t, Fz, win);
  if (encounter_resolved) s.Fz_amp_enc_N = fFz.components[0].amplitude;
  s.warnings = std::move(sr.warnings);
  for (double v : {s.KT_mean, s.KQ_mean, s.eta_mean, s.KT_amp_enc, s.KQ_amp_enc})
    if (!std::isfinite(v)) throw NumericalError("case " + spec.id + ": non-finite result");
  return r;
}

}  // namespace propwave
