#include "propwave/io/report.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>

#include "propwave/core/constants.hpp"
#include "propwave/io/result_table.hpp"
#include "propwave/io/results.hpp"
#include "propwave/seakeeping/strip_sources.hpp"

namespace propwave::io {
namespace {
// How strip theory's Frank sections treat their irregular frequencies, for the report.
std::string irregular_treatment(const StripOptions& o) {
  const std::string above = fmt::format("above {:.3g} of each section's first irregular frequency", o.irregular_guard);
  switch (o.irregular) {
    case StripOptions::IrregularFrequencies::lid: return fmt::format("a lid of {} panels {}", o.lid_panels, above);
    case StripOptions::IrregularFrequencies::lewis: return "Lewis forms " + above;
    case StripOptions::IrregularFrequencies::none: break;
  }
  return "irregular frequencies not treated";
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string figure(const std::vector<std::string>& figs, const std::string& name,
                   const std::string& caption) {
  if (!has(figs, name)) return "";
  return fmt::format("![{}](figures/{})\n\n*{}*\n\n", caption, name, caption);
}

}  // namespace

std::string report_markdown(const StudyConfig& cfg, const StudyResult& res,
                            const std::vector<std::string>& figs, const std::string& figure_note) {
  std::string md;
  md += fmt::format("# propwave study: {}\n\n", cfg.name);
  if (!cfg.description.empty()) md += cfg.description + "\n\n";
  md += "## Inputs\n\n";
  const Ship& s = cfg.ship;
  md += fmt::format(
      "- Ship {}: Lpp {:.4f} m, B {:.4f} m, T {:.4f} m, displacement {:.5g} m^3, kyy {:.4f} m, "
      "scale 1/{:.4g}; speed {:.4f} m/s (Fr {:.4f}).\n",
      s.name, s.lpp_m, s.beam_m, s.draft_m, s.displacement_m3, s.kyy_m, s.scale, s.speed_mps,
      s.froude());
  md += fmt::format("- Water: {}; rho {:.2f} kg/m^3, nu {:.4e} m^2/s, g {:.5f} m/s^2.\n",
                    cfg.water_label, cfg.water.density_kgpm3, cfg.water.kinematic_viscosity_m2ps,
                    cfg.water.gravity_mps2);
  const auto& p = cfg.propeller;
  md += fmt::format(
      "- Propeller {}: D {:.4f} m, Z {}, P/D {:.3f}, {}-handed; open-water curve `{}`; hub at "
      "({:.4f}, {:.4f}, {:.4f}) m in the ship frame.\n",
      p.name, p.diameter_m, p.blades, p.pitch_ratio,
      p.sense == RotationSense::right_handed ? "right" : "left", p.open_water.origin(),
      cfg.hub_position.x(), cfg.hub_position.y(), cfg.hub_position.z());
  std::string added = cfg.added_resistance->name();
  if (auto gb = std::dynamic_pointer_cast<const GerritsmaBeukelmanAddedResistance>(cfg.added_resistance))
    added += gb->motions() ? " on the " + cfg.motions->name() + " motions" : " on strip theory's motions";
  md += fmt::format("- Wake fraction w = {:.4f}, thrust deduction t = {:.4f}; calm-water resistance "
                    "R_c = {:.4g} N; added resistance from {} (sigma_aw).\n",
                    cfg.wake_fraction, cfg.thrust_deduction, cfg.calm_resistance_N, added);
  // The computed sources say how they were computed.
  std::string how;
  if (cfg.panel && std::dynamic_pointer_cast<const PanelMotions>(cfg.motions)) {
    const PanelSetup& ps = *cfg.panel;
    if (ps.options.free_surface == PanelOptions::FreeSurface::rankine)
      how = fmt::format(" (forward-speed Rankine panel method: {} panels on the half hull, free-surface panels {:.3g} Lpp long, "
                        "{} across, {:.3g} Lpp to the side; hull forces by {}; hull conditions about {})",
                        ps.mesh.panels.size(), ps.rankine.dx_L, ps.rankine.rows, ps.rankine.side_L,
                        ps.rankine.forces == RankineOptions::Forces::pressure ? "pressure integration" : "Tuck's theorem",
                        ps.rankine.steady_flow == RankineOptions::SteadyFlow::double_body ? "the double-body flow"
                                                                                           : "the uniform stream");
    else
    how = fmt::format(" (3-D panel method: {} panels on the half hull, {}; diffraction at the {} frequency)",
                      ps.mesh.panels.size(),
                      ps.mesh.lid_points.empty()
                          ? std::string("irregular frequencies not removed")
                          : fmt::format("{} interior free-surface points removing the irregular frequencies",
                                        ps.mesh.lid_points.size()),
                      ps.options.diffraction == DiffractionFrequency::encounter ? "encounter" : "wave");
  } else if (cfg.strip && std::dynamic_pointer_cast<const StripTheoryMotions>(cfg.motions)) {
    const auto& o = cfg.strip->options;
    how = fmt::format(" (strip theory, {}: {} sections, {}; {})",
                      o.formulation == StripFormulation::stf ? "STF 1970" : "Gerritsma & Beukelman 1967",
                      cfg.strip->model.sections.size(),
                      o.method == SectionMethod::frank ? fmt::format("Frank close-fit, {} panels, {}", o.panels, irregular_treatment(o))
                                                       : std::string("Lewis forms"),
                      o.formulation == StripFormulation::stf
                          ? fmt::format("diffraction at the {} frequency",
                                        o.diffraction == DiffractionFrequency::encounter ? "encounter" : "wave")
                          : std::string("the wave's share by the relative motion at Smith's equivalent depth"));
  }
  md += fmt::format("- Motions from {}{}; phases used as {}; pitch pivot: {}; wave orbital inflow {}.\n",
                    cfg.motions->name(), how,
                    cfg.phase_sign == PhaseSign::lag ? "lags, x = x_a sin(w t - phi) (method.md)"
                                                     : "printed, x = x_a sin(w t + phi) (the source's equations)",
                    to_string(cfg.pivot), cfg.orbital_inflow ? "on" : "off");
  if (cfg.wake_field) {
    const WakeFieldConfig& w = *cfg.wake_field;
    md += fmt::format("- The hull's wake field `{}`{} on the stream: disc-mean u_x/V {:.4f}, scaled to {}.\n",
                      w.field->origin(), w.half_disc ? " (half disc, mirrored)" : "", w.field->disc_mean_axial(w.hub_ratio),
                      w.scaling == WakeScaling::advance_speed ? "the advance speed V_A" : "the ship speed Vs");
  }
  md += fmt::format("- Solver `{}`; {} start-up + {} analysed encounter periods, {:.3g} deg of "
                    "shaft rotation per step.\n\n",
                    cfg.solver_name, cfg.time.startup_periods, cfg.time.encounter_periods,
                    cfg.time.degrees_per_step);

  md += "## Operating points (method.md steps 1-4)\n\n";
  md += "R_w = sigma_aw rho g zeta_a^2 B^2 / L; (1 - t) T = R; T = K_T(J) rho n^2 D^4; "
        "J = (1 - w) Vs / (n D). SI units: rad/s, m, N, rev/s.\n\n";
  md += markdown(selfprop_table(res.waves), 5) + "\n";
  md += figure(figs, "openwater.png", "Open-water curve with the self-propulsion operating points");
  md += figure(figs, "motions.png", "Heave and pitch transfer functions used (transfer_functions.csv)");
  md += figure(figs, "sigma_aw.png", "Non-dimensional added resistance");

  md += "## Propeller under prescribed motions (method.md steps 5-7)\n\n";
  md += "Means over whole encounter periods after the start-up; amplitudes by least-squares "
        "harmonic fit at the encounter rate (enc) and the blade rate (blade). Changes are against "
        "the no-motion case at the same n and J.\n\n";
  ResultTable t;
  t.columns = {"case", "motion", "J", "KT_mean", "10KQ_mean", "eta_mean", "dKT %", "dKQ %",
               "deta %", "KT_amp_enc", "KT_amp_blade"};
  std::map<std::pair<double, double>, const CaseSummary*> none;
  for (const auto& c : res.cases)
    if (c.motion == MotionConfig::none) none[{c.lambda_over_L, c.H_over_lambda}] = &c;
  for (const auto& c : res.cases) {
    auto it = none.find({c.lambda_over_L, c.H_over_lambda});
    auto pct = [&](double v, double b) -> Cell {
      if (it == none.end()) return std::string("-");
      return 100.0 * (v / b - 1.0);
    };
    t.add({c.id, to_string(c.motion), c.J, c.KT_mean, 10 * c.KQ_mean, c.eta_mean,
           it == none.end() ? Cell(std::string("-")) : pct(c.KT_mean, it->second->KT_mean),
           it == none.end() ? Cell(std::string("-")) : pct(c.KQ_mean, it->second->KQ_mean),
           it == none.end() ? Cell(std::string("-")) : pct(c.eta_mean, it->second->eta_mean),
           c.KT_amp_enc, c.KT_amp_blade});
  }
  md += markdown(t, 5) + "\n";
  md += figure(figs, "kt_vs_lambda.png", "Mean KT, 10KQ and eta versus lambda/L per motion configuration");
  md += figure(figs, "kt_vs_steepness.png", "Mean KT, 10KQ and eta versus steepness H/lambda per motion configuration");
  md += figure(figs, "amplitudes.png", "Encounter-rate amplitudes of KT and 10KQ");
  md += figure(figs, "timeseries.png", "Motion and force time histories of one case");
  md += figure(figs, "wake_field.png",
               cfg.solver_name == "vlm" ? "The hull's wake field seen from behind, and blade 1's thrust over a revolution in it"
                                        : "The hull's wake field seen from behind");
  if (!figure_note.empty()) md += "> " + figure_note + "\n\n";

  std::vector<std::string> warnings;
  for (const auto& c : res.cases)
    for (const auto& w : c.warnings) warnings.push_back(c.id + ": " + w);
  if (!warnings.empty()) {
    md += "## Warnings\n\n";
    for (const auto& w : warnings) md += "- " + w + "\n";
    md += "\n";
  }
  md += "## Conventions\n\n"
        "Ship frame moving with the mean speed: x forward, y to port, z up, origin at the centre "
        "of gravity's longitudinal position on the calm waterline. Wave elevation at the CG "
        "zeta = zeta_a sin(omega_e t); heave (up) and pitch (bow down) x = x_a sin(omega_e t - phi). "
        "Forces on the propeller in the shaft frame; T along +x (forward), Q the torque the shaft "
        "delivers. K_T = T/(rho n^2 D^4), K_Q = Q/(rho n^2 D^5), eta = J K_T/(2 pi K_Q) with the "
        "nominal J.\n\n"
        "Files: `summary.csv` / `summary.json` (one row per case), `selfprop.csv`, `openwater.csv`, "
        "`timeseries/<case>.csv`, `cases/<case>.json` (resume records).\n";
  return md;
}

}  // namespace propwave::io
