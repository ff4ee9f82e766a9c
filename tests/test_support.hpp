#pragma once
// Helpers shared by the tests: where the reference data and examples are, temporary folders,
// and running the command-line program.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include "propwave/io/hull_io.hpp"
#include "propwave/core/constants.hpp"
#include "propwave/seakeeping/strip_theory.hpp"
#include "propwave/seakeeping/wave_green.hpp"

namespace propwave::test {

inline std::filesystem::path shared_dir() { return PROPWAVE_SHARED_DIR; }
inline std::filesystem::path source_dir() { return PROPWAVE_SOURCE_DIR; }
inline std::filesystem::path example_dir() { return source_dir() / "examples/kcs_kp505"; }
inline std::filesystem::path paper_case() { return example_dir() / "paper.toml"; }

// The KCS model at 1/31.6 as method.md gives it: Lpp 230 m, T 10.8 m, LCG = LCB 1.48 % Lpp
// aft of midship, kyy = 0.25 L, displacement 52,030 m^3 (full scale).
inline StripShip kcs_model_ship() {
  StripShip s;
  s.lpp_m = 230.0 / 31.6;
  s.draft_m = 10.8 / 31.6;
  s.lcg_from_midship_m = -0.0148 * s.lpp_m;
  s.kyy_m = 0.25 * s.lpp_m;
  s.displacement_m3 = 52030.0 / (31.6 * 31.6 * 31.6);
  return s;
}

// The strip model of the KCS model from the NMRI offsets (kcs.fix scaled to 1/31.6) with
// kcs_model_ship(): the hull the panel-method tests mesh. Built once.
inline const StripModel& kcs_offsets_model() {
  static const StripModel m =
      make_strip_model(scaled(io::read_nmri_fix(shared_dir() / "data/kcs/kcs.fix", 230.0), 1.0 / 31.6), kcs_model_ship());
  return m;
}

// A floating hemisphere of radius 1, centre on the free surface: its y >= 0 half in
// n_polar x 2 n_polar flat panels, normals out of the body.
inline std::vector<wave_green::FlatPanel> half_hemisphere(int n_polar) {
  const int n_az = 2 * n_polar;
  auto pt = [](double th, double ph) {
    return Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), -std::cos(th));
  };
  std::vector<wave_green::FlatPanel> v;
  for (int i = 0; i < n_polar; ++i)
    for (int j = 0; j < n_az; ++j) {
      const double t0 = 0.5 * pi * i / n_polar, t1 = 0.5 * pi * (i + 1) / n_polar;
      const double p0 = pi * j / n_az, p1 = pi * (j + 1) / n_az;
      wave_green::FlatPanel p = wave_green::make_flat_panel({pt(t1, p0), pt(t1, p1), pt(t0, p1), pt(t0, p0)});
      if (p.vertices.size() < 3) continue;
      if (p.normal.dot(p.centroid) < 0) p = wave_green::make_flat_panel({pt(t0, p0), pt(t0, p1), pt(t1, p1), pt(t1, p0)});
      v.push_back(p);
    }
  return v;
}

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("propwave_test_" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& s) const { return path_ / s; }

 private:
  std::filesystem::path path_;
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// Replaces the first occurrence of 'from' (which must exist) in the text.
inline std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not found";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A copy of the reference case in a temporary folder, with its tables, ready to be edited.
inline std::filesystem::path copy_example(const TempDir& dir) {
  for (const auto& e : std::filesystem::directory_iterator(example_dir()))
    std::filesystem::copy_file(e.path(), dir / e.path().filename().string(),
                               std::filesystem::copy_options::overwrite_existing);
  return dir / "paper.toml";
}

struct CliResult {
  int rc = -1;
  std::string out, err;
};

inline CliResult run_cli(const std::string& args, const TempDir& scratch) {
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd = std::string(PROPWAVE_BINARY) + " " + args + " > '" + out.string() +
                          "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace propwave::test
