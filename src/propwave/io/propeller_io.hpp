#pragma once
// Propeller blade geometry files (docs/propeller.md): a TOML header naming the propeller and
// its section table, or a Wageningen B-series definition.
//
//   [propeller]
//   name = "DTMB 4119"; blades = 3; diameter_m = 0.3048; hub_ratio = 0.2; rotation = "right"
//   meanline = "naca_a08"          # naca_a08 | parabolic | flat
//   thickness = "naca66_dtrc"      # naca66_dtrc | parabolic | elliptic
//   sections = "dtmb4119.csv"      # CSV: r_R, c_D, P_D, t0_c, f0_c [, skew_deg, rake_D]
//   # or sections_openprop = "Geometry.txt"  (OpenProp's table: r/R c/D t0/c f0/c P/D pitch skew rake/D)
//   [propeller.wageningen_b]       # instead of a table
//   ae_a0 = 0.8; pitch_ratio = 1.0; outline = "wageningen_b_outline.csv"
//   [propeller.scaling]            # optional, applied last (calibration)
//   pitch_factor = 1.0; camber_factor = 1.0
#include <filesystem>
#include <memory>
#include <string>

#include "propwave/propeller/geometry.hpp"
#include "propwave/propeller/surface.hpp"

namespace propwave::io {

class TomlSection;

PropellerGeometry read_propeller_geometry(const std::filesystem::path& path);
// The [propeller] table of a geometry file, already open (used by the case file too).
PropellerGeometry read_propeller_geometry(TomlSection& section);

// OpenProp's "..._Geometry.txt" table: header lines, then rows of
// r/R c/D t0/c f0/c P/D pitch(deg) skew(deg) rake/D.
std::vector<RadialSection> read_openprop_table(const std::filesystem::path& path);

// Writes a geometry file and its section table beside it (the calibrated propeller).
void write_propeller_geometry(const std::filesystem::path& toml_path, const PropellerGeometry& g,
                              const std::string& comment);

// Binary STL of a triangle mesh (little-endian, 32-bit floats).
std::string stl_binary(const TriangleMesh& m, const std::string& header);

}  // namespace propwave::io
