#pragma once
// Study results on disk: the per-case records that make a study resumable, the time series,
// and the summary tables (CSV and JSON).
//
//   DIR/cases/<case>.json       one finished case (summary row + fingerprint), for --resume
//   DIR/timeseries/<case>.csv   t, zeta, z, theta, z_hub, T, Q, KT, KQ, Fy, Fz, My, Mz
//   DIR/summary.csv, summary.json, selfprop.csv, openwater.csv
//   DIR/<name>.csv              a table the solver prepared (the surrogate's surrogate_table.csv)
//   DIR/other_solvers/<case>.<solver>.json, DIR/timeseries/<case>.<solver>.csv   other solvers' rows
#include <filesystem>
#include <mutex>

#include <nlohmann/json.hpp>

#include "propwave/io/result_table.hpp"
#include "propwave/study/runner.hpp"

namespace propwave::io {

ResultTable selfprop_table(const std::vector<WaveCase>& waves);
// Adds KT/KQ/eta changes in % against the 'none' case of the same wave, when present.
ResultTable summary_table(const std::vector<CaseSummary>& cases);
ResultTable open_water_table(const OpenWaterCurve& curve);

nlohmann::json case_to_json(const CaseSummary& s);
CaseSummary case_from_json(const nlohmann::json& j);  // throws on a malformed record
std::string timeseries_csv(const CaseResult& r, const StudyConfig& cfg);

class DirectoryCaseStore final : public CaseStore {
 public:
  DirectoryCaseStore(std::filesystem::path dir, const StudyConfig& cfg);
  std::optional<CaseSummary> finished(const CaseSpec& spec,
                                      const std::string& fingerprint) const override;
  void save(const CaseResult& result, const std::string& fingerprint) override;

 private:
  std::filesystem::path dir_;
  const StudyConfig& cfg_;
};

nlohmann::json versions_json();

// Rows of other solvers on a study's cases (a RANS run, 'propwave cfd post --into DIR'):
// DIR/other_solvers/<case>.<solver>.json and DIR/timeseries/<case>.<solver>.csv. They are kept
// beside the study's own rows in summary.csv and summary.json ("other_solvers"), by this and by
// every later 'propwave run' into DIR, and listed in a section at the end of report.md.
inline constexpr const char* other_solvers_marker = "<!-- propwave: other solvers -->";
std::vector<CaseSummary> other_solver_rows(const std::filesystem::path& dir);
std::string other_solvers_markdown(const std::vector<CaseSummary>& own,
                                   const std::vector<CaseSummary>& others);
// Adds (or replaces) one row: InputError when DIR is not a study folder. Returns notes for the
// user (the study has no such case, or ran it at another J or n).
std::vector<std::string> merge_other_solver_row(const std::filesystem::path& dir, const CaseResult& r,
                                                const StudyConfig& cfg);

// summary.csv, summary.json (rows + resolved inputs + versions), selfprop.csv, openwater.csv;
// the rows include 'others', DIR's other_solvers records (other_solver_rows(dir)).
void write_study_tables(const std::filesystem::path& dir, const StudyConfig& cfg,
                        const StudyResult& res, const nlohmann::json& inputs,
                        const std::vector<CaseSummary>& others);

}  // namespace propwave::io
