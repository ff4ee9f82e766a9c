#pragma once
// Study results on disk: the per-case records that make a study resumable, the time series,
// and the summary tables (CSV and JSON).
//
//   DIR/cases/<case>.json       one finished case (summary row + fingerprint), for --resume
//   DIR/timeseries/<case>.csv   t, zeta, z, theta, z_hub, T, Q, KT, KQ, Fy, Fz, My, Mz
//   DIR/summary.csv, summary.json, selfprop.csv, openwater.csv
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

// summary.csv, summary.json (rows + resolved inputs + versions), selfprop.csv, openwater.csv.
void write_study_tables(const std::filesystem::path& dir, const StudyConfig& cfg,
                        const StudyResult& res, const nlohmann::json& inputs);

}  // namespace propwave::io
