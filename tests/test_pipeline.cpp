// The study pipeline on the reference case: matrix, motions, quasi-steady solver, resume.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/io/case_file.hpp"
#include "propwave/io/results.hpp"
#include "propwave/propeller/quasi_steady.hpp"
#include "propwave/study/pipeline.hpp"
#include "propwave/study/runner.hpp"
#include "test_support.hpp"

using namespace propwave;
using propwave::test::paper_case;

namespace {
const StudyConfig& paper() {
  static const StudyConfig cfg = io::read_case_file(paper_case());
  return cfg;
}

class MemoryStore final : public CaseStore {
 public:
  std::optional<CaseSummary> finished(const CaseSpec& s, const std::string& fp) const override {
    auto it = saved.find(s.id);
    if (it == saved.end() || it->second.first != fp) return std::nullopt;
    return it->second.second;
  }
  void save(const CaseResult& r, const std::string& fp) override {
    std::lock_guard lock(mu);
    saved[r.summary.id] = {fp, r.summary};
  }
  std::map<std::string, std::pair<std::string, CaseSummary>> saved;
  std::mutex mu;
};

class CountingProgress final : public ProgressSink {
 public:
  void case_done(const CaseSummary&, std::size_t, std::size_t, bool skipped) override {
    ++(skipped ? kept : ran);
  }
  int ran = 0, kept = 0;
};
}  // namespace

TEST(Pipeline, ReferenceMatrixHasThirtySixCasesWithReadableIds) {
  const auto waves = evaluate_wave_cases(paper());
  ASSERT_EQ(waves.size(), 9u);
  const auto specs = expand_matrix(paper(), waves);
  ASSERT_EQ(specs.size(), 36u);
  EXPECT_EQ(case_id(1.15, 1.0 / 60.0, MotionConfig::heave_pitch), "lam1.150_H1-60_heave_pitch");
  EXPECT_EQ(case_id(1.0, 0.0123, MotionConfig::none), "lam1.000_H0.0123_none");
}

TEST(Pipeline, MotionAmplitudesFollowMethodStep5) {
  const auto wc = evaluate_wave_case(paper(), 1.15, 1.0 / 60.0);
  const auto s = motion_spec(paper(), wc, MotionConfig::heave_pitch);
  EXPECT_NEAR(s.heave.amplitude, 0.996 * wc.wave.amplitude_m, 1e-12);
  EXPECT_NEAR(s.pitch.amplitude, 0.844 * wc.wave.wave_number * wc.wave.amplitude_m, 1e-12);
  EXPECT_NEAR(s.heave.phase, 0.3397, 1e-12);  // lag: z = A sin(w t - phi)
  EXPECT_DOUBLE_EQ(s.heave.omega, wc.wave.omega_e);
  const auto h = motion_spec(paper(), wc, MotionConfig::heave);
  EXPECT_EQ(h.pitch.amplitude, 0.0);
  StudyConfig printed = paper();
  printed.phase_sign = PhaseSign::printed;
  EXPECT_NEAR(motion_spec(printed, wc, MotionConfig::heave).heave.phase, -0.3397, 1e-12);
}

TEST(QuasiSteady, WithoutMotionReproducesTheOpenWaterPoint) {
  const auto wc = evaluate_wave_case(paper(), 1.15, 1.0 / 60.0);
  const auto solver = make_solver("quasi-steady", Settings("t"), paper().propeller);
  const CaseResult r = run_case(paper(), wc, {"x", 0, MotionConfig::none}, *solver);
  EXPECT_NEAR(r.summary.KT_mean, wc.operating.KT, 1e-12);
  EXPECT_NEAR(r.summary.KQ_mean, wc.operating.KQ, 1e-12);
  EXPECT_NEAR(r.summary.KT_amp_enc, 0.0, 1e-12);
}

TEST(QuasiSteady, PitchOnlyTiltsTheAxialInflowByCosTheta) {
  // Pitch about the hub at constant V_A: V_ax = V_A cos(theta), so J(t) = J cos(theta(t)).
  const auto wc = evaluate_wave_case(paper(), 1.15, 1.0 / 60.0);
  const PropellerKinematics k(motion_spec(paper(), wc, MotionConfig::pitch));
  const StreamWithWaves inflow(wc.operating.advance_speed_mps, std::nullopt);
  const QuasiSteadySolver solver{Settings("t")};
  const TimeGrid grid{wc.wave.encounter_period_s, wc.wave.encounter_period_s / 200};
  const SolverRequest rq{paper().propeller, k, inflow, paper().water, wc.operating.n_rps,
                         wc.operating.advance_speed_mps, grid};
  const SolverResult r = solver.run(rq);
  const double n = wc.operating.n_rps, D = paper().propeller.diameter_m, rho = paper().water.density_kgpm3;
  for (std::size_t i = 0; i < r.history.t.size(); i += 37) {
    const double th = k.at(r.history.t[i]).pitch_rad;
    const double KT = r.history.force[i].x() / (rho * n * n * std::pow(D, 4));
    EXPECT_NEAR(KT, paper().propeller.open_water.KT(wc.operating.J * std::cos(th)), 1e-12);
  }
}

TEST(QuasiSteady, PureHeaveIsCrossflowAndChangesNothing) {
  const auto wc = evaluate_wave_case(paper(), 1.3, 1.0 / 30.0);
  const auto solver = make_solver("quasi-steady", Settings("t"), paper().propeller);
  const CaseResult none = run_case(paper(), wc, {"a", 0, MotionConfig::none}, *solver);
  const CaseResult heave = run_case(paper(), wc, {"b", 0, MotionConfig::heave}, *solver);
  EXPECT_NEAR(heave.summary.KT_mean, none.summary.KT_mean, 1e-12);
  EXPECT_GT(heave.summary.hub_heave_amp_m, 0.1);  // it did move
}

// The quasi-steady heave-and-pitch thrust has no blade-rate part (the open-water curve has none)
// and no encounter-rate part (with the pivot at the propeller the motions act at twice it), but
// its cos(theta) and z' sin(theta) carry four times the encounter rate; fitted along with the
// reported harmonics, that content no longer leaks into them (2e-9 of the mean did into the
// blade rate's at lambda/L 1.3, H/lambda 1/30, which is not a whole number of encounter rates).
TEST(QuasiSteady, HeaveAndPitchHaveNoEncounterOrBladeRateHarmonics) {
  const auto wc = evaluate_wave_case(paper(), 1.3, 1.0 / 30.0);
  const auto solver = make_solver("quasi-steady", Settings("t"), paper().propeller);
  const CaseResult r = run_case(paper(), wc, {"hp", 0, MotionConfig::heave_pitch}, *solver);
  EXPECT_EQ(r.summary.KT_amp_blade, 0.0);
  EXPECT_EQ(r.summary.KQ_amp_blade, 0.0);
  EXPECT_EQ(r.summary.KT_amp_enc, 0.0);
  EXPECT_GT(r.summary.KT_amp_2enc, 1e-3);  // the motions' effect is there, at twice the encounter rate
}

TEST(QuasiSteady, CgPivotAddsLeverArmHeaveOfTheHub) {
  StudyConfig cfg = paper();
  cfg.pivot = PitchPivot::cg;
  const auto wc = evaluate_wave_case(cfg, 1.15, 1.0 / 60.0);
  const auto solver = make_solver("quasi-steady", Settings("t"), paper().propeller);
  const CaseResult r = run_case(cfg, wc, {"p", 0, MotionConfig::pitch}, *solver);
  // Hub heave amplitude ~ |x_p| theta_a for pitch alone about the CG.
  const double expect = std::abs(cfg.hub_position.x()) * r.summary.pitch_amp_rad;
  EXPECT_NEAR(r.summary.hub_heave_amp_m, expect, 0.01 * expect);
}

TEST(StudyRunner, ResumeSkipsFinishedCasesAndRerunsChangedInputs) {
  StudyConfig cfg = paper();
  cfg.lambda_over_L = {1.15};
  cfg.H_over_lambda = {1.0 / 60.0};
  MemoryStore store;
  CountingProgress p1, p2, p3;
  RunOptions opt;
  opt.jobs = 2;
  opt.fingerprint = "A";
  const StudyResult first = run_study(cfg, opt, store, p1);
  EXPECT_EQ(p1.ran, 4);
  opt.resume = true;
  const StudyResult again = run_study(cfg, opt, store, p2);
  EXPECT_EQ(p2.kept, 4);
  EXPECT_EQ(p2.ran, 0);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(again.cases[i].KT_mean, first.cases[i].KT_mean);
  opt.fingerprint = "B";  // inputs changed
  (void)run_study(cfg, opt, store, p3);
  EXPECT_EQ(p3.ran, 4);

  // With every case kept the solver is not prepared (the surrogate's table is not rebuilt):
  // a blade solver without a blade, which could not be built, is not asked to be.
  StudyConfig blade = cfg;
  blade.solver_name = "vlm";
  CountingProgress p4;
  const StudyResult kept = run_study(blade, opt, store, p4);
  EXPECT_EQ(p4.kept, 4);
  EXPECT_DOUBLE_EQ(kept.cases[0].KT_mean, first.cases[0].KT_mean);
  opt.fingerprint = "C";
  EXPECT_THROW((void)run_study(blade, opt, store, p4), InputError);
}

TEST(Results, CaseRecordRoundTripsThroughJson) {
  const auto wc = evaluate_wave_case(paper(), 1.0, 1.0 / 90.0);
  const auto solver = make_solver("quasi-steady", Settings("t"), paper().propeller);
  const CaseResult r = run_case(paper(), wc, {"lam1.000_H1-90_pitch", 0, MotionConfig::pitch}, *solver);
  const CaseSummary back = io::case_from_json(io::case_to_json(r.summary));
  EXPECT_EQ(back.id, r.summary.id);
  EXPECT_EQ(back.motion, MotionConfig::pitch);
  EXPECT_DOUBLE_EQ(back.KT_mean, r.summary.KT_mean);
  EXPECT_DOUBLE_EQ(back.KQ_amp_enc, r.summary.KQ_amp_enc);
}
