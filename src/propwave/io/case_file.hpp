#pragma once
// The study case file (TOML), documented key by key in docs/case-file.md.
#include <cstddef>
#include <filesystem>
#include <functional>

#include <nlohmann/json.hpp>

#include "propwave/study/config.hpp"

namespace propwave::io {

// Reads and checks the whole file; every table it names is read too. Throws InputError.
// overrides: "key.path=VALUE" settings applied on top of the file (the --set option).
// check_study_wave_lengths: evaluate the motions and sigma_aw at every [study] wave length, so
// that one outside a table (or a mesh's range) fails now; commands that evaluate other wave
// lengths or frequencies (rao, radiation) leave it off, which saves the computed sources' cost.
StudyConfig read_case_file(const std::filesystem::path& path,
                           const std::vector<std::string>& overrides = {},
                           bool check_study_wave_lengths = true);

// The check read_case_file makes with check_study_wave_lengths: the motions and sigma_aw at
// every study wave length (InputError for one outside a table or a mesh's range). 'progress'
// is called after each (done, total, lambda/L): with the panel method a wave length takes
// seconds, and a command that reads the case with the check off calls this with a reporter.
void check_study_wave_lengths(const StudyConfig& cfg,
                              const std::function<void(std::size_t, std::size_t, double)>& progress = {});

// Everything the results depend on, including the contents of the tables, as JSON: written
// into summary.json and hashed into the resume fingerprint.
nlohmann::json resolved_inputs(const StudyConfig& cfg);

// The Liu & Papanikolaou added resistance for the study's ship: C_B defaults to
// displacement / (L B T), the length of entrance to the hull's (InputError without either).
std::shared_ptr<const AddedResistanceSource> make_liu_papanikolaou(const StudyConfig& cfg,
                                                                   std::optional<double> block_coefficient,
                                                                   std::optional<double> entrance_length_m);

}  // namespace propwave::io
