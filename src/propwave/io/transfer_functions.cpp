#include "propwave/io/transfer_functions.hpp"

#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "propwave/core/error.hpp"
#include "propwave/core/parallel.hpp"
#include "propwave/io/case_file.hpp"
#include "propwave/io/toml_reader.hpp"
#include "propwave/resistance/liu_papanikolaou.hpp"
#include "propwave/seakeeping/strip_sources.hpp"
#include "propwave/waves/regular_wave.hpp"

namespace propwave::io {
namespace {
double parse_number(const std::string& s, const std::string& text, const std::string& option) {
  const std::optional<double> v = parse_number_text(s);
  if (!v || !(*v > 0) || !std::isfinite(*v))
    throw InputError("command line", option, "\"" + text + "\"", "START:STOP:STEP or a comma list of finite, positive numbers");
  return *v;
}

// The table's rows (numbers), one per key, computed over the cores and added in key order.
void add_rows_in_parallel(ResultTable& t, const std::vector<double>& keys,
                          const std::function<std::vector<double>(double)>& row, const RowProgress& progress) {
  std::vector<std::vector<double>> rows(keys.size());
  for_each_key_in_parallel(keys, [&](std::size_t i) { rows[i] = row(keys[i]); }, progress);
  for (const auto& r : rows) t.add(std::vector<Cell>(r.begin(), r.end()));
}
}  // namespace

void for_each_key_in_parallel(const std::vector<double>& keys, const std::function<void(std::size_t)>& f,
                              const RowProgress& progress) {
  std::mutex mu;
  std::size_t done = 0;
  parallel_for(keys.size(), [&](std::size_t i) {
    f(i);
    if (!progress) return;
    std::lock_guard lock(mu);
    progress(++done, keys.size(), keys[i]);
  });
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    const auto a = text.find(':'), b = text.find(':', a + 1);
    if (b == std::string::npos) throw InputError("command line", option, "\"" + text + "\"", "START:STOP:STEP");
    const double lo = parse_number(text.substr(0, a), text, option);
    const double hi = parse_number(text.substr(a + 1, b - a - 1), text, option);
    const double step = parse_number(text.substr(b + 1), text, option);
    if (!(hi >= lo)) throw InputError("command line", option, "\"" + text + "\"", "STOP >= START");
    const auto n = static_cast<long>(std::floor((hi - lo) / step + 1e-9));
    if (n > 100000) throw InputError("command line", option, "\"" + text + "\"", "at most 100000 values");
    for (long i = 0; i <= n; ++i) out.push_back(lo + static_cast<double>(i) * step);
  } else {
    std::size_t start = 0;
    while (start <= text.size()) {
      const auto comma = text.find(',', start);
      out.push_back(parse_number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), text, option));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return out;
}

std::vector<double> parse_lambda_range(const std::string& text) { return parse_number_list(text, "--lambda-over-L"); }

ResultTable radiation_table(const StudyConfig& cfg, const std::vector<double>& omegas, bool forward_speed,
                            const RowProgress& progress) {
  const double U = cfg.ship.speed_mps;
  std::function<RadiationCoefficients(double)> coefficients;
  if (std::dynamic_pointer_cast<const StripTheoryMotions>(cfg.motions) && cfg.strip) {
    if (forward_speed) {
      // The formulation's own (strip_forward_speed); speed terms in the restoring (Gerritsma &
      // Beukelman's) folded into the added mass as -C / omega^2.
      coefficients = [&cfg, U](double w) {
        const ForwardSpeedCoefficients f = strip_forward_speed(cfg.strip->model, cfg.strip->options, w, U, cfg.water);
        RadiationCoefficients c;
        c.added_mass = f.added_mass - f.restoring / (w * w);
        c.damping = f.damping;
        return c;
      };
    } else {
      coefficients = [&](double w) { return strip_radiation(cfg.strip->model, cfg.strip->options, w, cfg.water); };
    }
  } else if (std::dynamic_pointer_cast<const PanelMotions>(cfg.motions) && cfg.panel) {
    const PanelSetup& p = *cfg.panel;
    if (forward_speed && p.options.free_surface == PanelOptions::FreeSurface::rankine) {
      // The Rankine method's own forward-speed coefficients carry the speed already.
      auto fs = std::make_shared<const FreeSurfaceGrid>(make_free_surface_grid(p.strip->model, p.rankine, U == 0.0));
      coefficients = [&p, &cfg, U, fs](double w) {
        return rankine_solve(p.strip->model, p.mesh, *fs, p.rankine, w, U, 0.0, cfg.water).coefficients;
      };
    } else {
      // The zero-speed Green function's, with STF's speed terms at forward speed.
      coefficients = [&p, &cfg, U, forward_speed](double w) {
        const RadiationCoefficients c =
            panel_radiation(p.mesh, w, cfg.water.gravity_mps2, cfg.water.density_kgpm3, p.strip->model.zg_m);
        return forward_speed ? stf_speed_terms(c, U, w) : c;
      };
    }
  } else {
    throw InputError(cfg.case_file.string(), "motions.source", "\"" + cfg.motions->name() + "\"",
                     "\"strip_theory\" or \"panel\": the coefficients are computed from the [hull]");
  }
  ResultTable t;
  t.columns = {"omega", "A33", "B33", "A35", "B35", "A53", "B53", "A55", "B55"};
  add_rows_in_parallel(t, omegas, [&](double w) -> std::vector<double> {
    const RadiationCoefficients c = coefficients(w);
    return {w, c.added_mass(0, 0), c.damping(0, 0), c.added_mass(0, 1), c.damping(0, 1), c.added_mass(1, 0),
            c.damping(1, 0), c.added_mass(1, 1), c.damping(1, 1)};
  }, progress);
  return t;
}

ResultTable transfer_function_table(const StudyConfig& cfg, const std::vector<double>& lols, bool sigma,
                                    const RowProgress& progress) {
  ResultTable t;
  t.columns = {"lambda_L", "omega_e", "heave_amp", "heave_phase", "pitch_amp", "pitch_phase",
               "prop_heave_amp", "prop_heave_phase"};
  std::vector<std::pair<std::string, std::shared_ptr<const AddedResistanceSource>>> methods;
  if (sigma) {
    t.columns.push_back("sigma_aw");
    if (cfg.strip) methods.emplace_back("gerritsma_beukelman", std::make_shared<GerritsmaBeukelmanAddedResistance>(cfg.strip));
    if (auto lp = std::dynamic_pointer_cast<const LiuPapanikolaouAddedResistance>(cfg.added_resistance))
      methods.emplace_back("liu_papanikolaou", lp);
    else if (cfg.strip)
      methods.emplace_back("liu_papanikolaou", make_liu_papanikolaou(cfg, std::nullopt, std::nullopt));
    for (const auto& m : methods) t.columns.push_back("sigma_aw_" + m.first);
  }
  add_rows_in_parallel(t, lols, [&](double lol) {
    const RegularWave w = head_wave(lol * cfg.ship.lpp_m, 0.0, cfg.ship.speed_mps, cfg.water.gravity_mps2);
    const MotionRao r = cfg.motions->at(lol);
    const auto [zp, pp] = vertical_motion(r, w.wave_number, cfg.hub_position.x());
    std::vector<double> row{lol, w.omega_e, r.heave_amp, r.heave_phase, r.pitch_amp, r.pitch_phase, zp, pp};
    if (sigma) {
      row.push_back(cfg.added_resistance->sigma_aw(lol));
      for (const auto& m : methods) row.push_back(m.second->sigma_aw(lol));
    }
    return row;
  }, progress);
  return t;
}

}  // namespace propwave::io
