#pragma once
#include <optional>
// The method's steps for one study, as values in and values out (method.md section 2).
#include <string>
#include <vector>

#include "propwave/analysis/time_series.hpp"
#include "propwave/propulsion/self_propulsion.hpp"
#include "propwave/resistance/resistance.hpp"
#include "propwave/seakeeping/motion_rao.hpp"
#include "propwave/study/config.hpp"
#include "propwave/waves/regular_wave.hpp"

namespace propwave {

// Steps 1-4 for one (lambda/L, H/lambda): wave, motions, resistance, operating point.
struct WaveCase {
  double lambda_over_L = 0;
  double H_over_lambda = 0;
  RegularWave wave;
  MotionRao rao;
  ResistanceInWaves resistance;
  SelfPropulsionPoint operating;
};

WaveCase evaluate_wave_case(const StudyConfig& cfg, double lambda_over_L, double H_over_lambda);
// Every (lambda/L, H/lambda) of the study, lambda/L outer.
std::vector<WaveCase> evaluate_wave_cases(const StudyConfig& cfg);

// One run of the matrix: a wave case and a motion configuration.
struct CaseSpec {
  std::string id;  // e.g. "lam1.150_H1-60_heave_pitch"
  std::size_t wave_index = 0;
  MotionConfig motion = MotionConfig::none;
};

std::string case_id(double lambda_over_L, double H_over_lambda, MotionConfig m);
std::vector<CaseSpec> expand_matrix(const StudyConfig& cfg, const std::vector<WaveCase>& waves);

// The prescribed motion of step 5 for a wave case and configuration.
PropellerMotionSpec motion_spec(const StudyConfig& cfg, const WaveCase& wc, MotionConfig m);

// Time span of a case: start-up plus analysed encounter periods.
TimeGrid time_grid(const StudyConfig& cfg, const WaveCase& wc);
AnalysisWindow analysis_window(const StudyConfig& cfg, const WaveCase& wc);

// What one case produced: the summary row and the histories behind it.
struct CaseSummary {
  std::string id;
  double lambda_over_L = 0, H_over_lambda = 0;
  MotionConfig motion = MotionConfig::none;
  std::string solver;
  double J = 0, n_rps = 0, advance_speed_mps = 0;
  double omega_e = 0, encounter_period_s = 0, zeta_a_m = 0;
  double heave_amp_m = 0, pitch_amp_rad = 0;     // amplitudes applied (0 when switched off)
  double heave_phase_rad = 0, pitch_phase_rad = 0;  // phases subtracted in sin(w t - phase)
  double hub_heave_amp_m = 0;                    // vertical motion amplitude of the hub
  double KT_mean = 0, KQ_mean = 0, eta_mean = 0;
  double T_mean_N = 0, Q_mean_Nm = 0;
  double KT_amp_enc = 0, KQ_amp_enc = 0, KT_phase_enc = 0, KQ_phase_enc = 0;
  double KT_amp_2enc = 0, KQ_amp_2enc = 0;
  double KT_amp_blade = 0, KQ_amp_blade = 0;
  double Fy_mean_N = 0, Fz_mean_N = 0, Fz_amp_enc_N = 0;
  double wall_s = 0;
  std::vector<std::string> warnings;
};

struct CaseResult {
  CaseSummary summary;
  ForceHistory history;
  std::vector<double> zeta, heave, pitch, hub_z;  // sampled with history.t
};

CaseResult run_case(const StudyConfig& cfg, const WaveCase& wc, const CaseSpec& spec,
                    const PropellerSolver& solver);
// The summary row and sampled motions of a solver's force history (shaft frame, moments about
// the hub): what run_case does after the solver, shared with external solvers (cfd post).
// The window defaults to the study's (analysis_window).
CaseResult summarize_case(const StudyConfig& cfg, const WaveCase& wc, const CaseSpec& spec,
                          SolverResult result, const std::string& solver_name,
                          std::optional<AnalysisWindow> window = std::nullopt);

}  // namespace propwave
