#pragma once
// Running an OpenFOAM case written by write_openfoam_case: meshing, then pimpleFoam serially
// or under MPI, each tool's output in DIR/log.<tool>, costs in DIR/propwave/run.json.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace propwave::cfd {

struct RunOptions {
  int processors = 0;          // 0: the case's setting (propwave_case.json)
  bool mesh_only = false;      // stop after meshing
  bool move_mesh_only = false; // moveDynamicMesh instead of the flow solver
  bool progress = true;        // a bar on a terminal, lines in a log (stderr)
};

struct RunReport {
  long cells = 0;
  int processors = 1;
  double mesh_wall_s = 0, solve_wall_s = 0;
  double reached_time = 0;
};

// Throws Error when a tool is missing or fails (the message names its log).
RunReport run_openfoam(const std::filesystem::path& dir, const RunOptions& opt);

// "Time = X" lines of a solver log: the last X (0 when none).
double last_time_in_log(const std::string& text);

}  // namespace propwave::cfd
