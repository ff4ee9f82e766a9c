#pragma once
// Transfer-function tables of a study's motion source over a lambda/L range, for the rao
// command and the report.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "propwave/io/result_table.hpp"
#include "propwave/study/config.hpp"

namespace propwave::io {

// Called after each row: (rows done, rows in all, the row's lambda/L or omega).
using RowProgress = std::function<void(std::size_t, std::size_t, double)>;

// f(i) for every keys[i], over the cores (each independent; a panel solve inside one then runs
// on its thread alone, core/parallel.hpp), telling progress of each as it finishes, from
// whichever thread finished it: (done, keys in all, the key just done).
void for_each_key_in_parallel(const std::vector<double>& keys, const std::function<void(std::size_t)>& f,
                              const RowProgress& progress);

// "0.6:2.0:0.05" (inclusive) or "1.0,1.15,1.3", positive numbers; InputError naming the
// command-line option otherwise.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);
// parse_number_list for --lambda-over-L.
std::vector<double> parse_lambda_range(const std::string& text);

// The heave and pitch added mass and damping of the case's motion source (strip_theory or
// panel; InputError otherwise) at each frequency: columns omega [rad/s], A33 [kg], B33 [kg/s],
// A35, A53 [kg m], B35, B53 [kg m/s], A55 [kg m^2], B55 [kg m^2/s], pitch bow down about the
// CG. Zero-speed (the free-surface Green function's, with either panel free surface), or with
// forward_speed the coefficients at the ship's speed that the equations of motion use: the
// strip formulation's (strip_forward_speed; Gerritsma & Beukelman's speed terms in the
// restoring folded into the added mass as -C / omega^2), the panel method's with STF's speed
// terms on its zero-speed ones (stf_speed_terms), or the Rankine method's own with
// panel.free_surface = rankine (omega is then the encounter frequency; below tau = 1/4 the
// method refuses, InputError). No refusal near irregular frequencies: the values are printed as
// computed, so that they can be inspected there.
ResultTable radiation_table(const StudyConfig& cfg, const std::vector<double>& omega, bool forward_speed = false,
                            const RowProgress& progress = {});

// Columns lambda_L, omega_e, heave_amp, heave_phase, pitch_amp, pitch_phase, prop_heave_amp,
// prop_heave_phase; with sigma: sigma_aw (the case's source), then sigma_aw_<method> for
// each method the case can evaluate (gerritsma_beukelman with a hull, liu_papanikolaou).
ResultTable transfer_function_table(const StudyConfig& cfg, const std::vector<double>& lambda_over_L,
                                    bool sigma, const RowProgress& progress = {});

}  // namespace propwave::io
