#pragma once
// Motion transfer functions from other seakeeping codes, converted to method.md's convention
// (docs/conventions.md): heave_amp = z_a/zeta_a and pitch_amp = theta_a/(k zeta_a) at the CG,
// phases as lags behind the wave at the CG, x = x_a sin(omega t - phi), pitch bow down,
// head waves. Each reader's assumptions are listed with it and tested with a hand-made file.
#include <filesystem>
#include <string>
#include <vector>

#include "propwave/seakeeping/motion_rao.hpp"

namespace propwave::io {

struct ForeignRaoOptions {
  double lpp_m = 0;               // ship length, to express the wave length as lambda/L
  double ulen_m = 1.0;            // WAMIT ULEN (rotations are non-dimensional with it)
  double origin_x_from_cg_m = 0;  // x of the code's reference point, + forward of the CG
  double heading_deg = 180.0;     // the heading to extract (head waves: 180)
  double g = 9.80665;
};

// WAMIT numeric output .4 (motions): lines "PER BETA MODE MOD PHA RE IM". Assumed: PER the
// wave period [s] (deep water: lambda = g PER^2 / (2 pi)), BETA the direction the waves travel
// relative to +x (x towards the bow, 180 = head waves), modes 3 (heave, MOD = |xi3|/A) and 5
// (pitch about +y, y to port: bow down; MOD = |xi5| ULEN / A), the time factor e^{i omega t}
// and phases in degrees that lead the incident wave elevation at the origin:
// x(t) = MOD cos(omega t + PHA) for the wave A cos(omega t) there (WAMIT User Manual, ch. 4).
MotionRaoTable read_wamit_4(const std::filesystem::path& path, const ForeignRaoOptions& o);

// ANSYS AQWA listing (.LIS), the displacement block "R.A.O.S-VARIATION WITH WAVE
// PERIOD/FREQUENCY" (the VEL and ACC blocks are skipped): rows "PERIOD FREQ DIRECTION" then
// amplitude and phase for X, Y, Z, RX, RY, RZ; further directions of the same period on
// continuation rows "DIRECTION" + 12 values. Assumed: translations in m/m, rotations in deg/m,
// RY positive bow down (x forward, z up), direction = where the waves travel measured from +x
// (180 = head waves), phases in degrees leading the wave crest at the RAO reference point
// (the CG by default): x(t) = A cos(omega t + phase).
MotionRaoTable read_aqwa_lis(const std::filesystem::path& path, const ForeignRaoOptions& o);

// Writes a WAMIT-style .4 file (modes 3 and 5, head waves, origin at the CG, ULEN as given)
// from transfer functions in the project's convention; read_wamit_4 reads it back.
std::string wamit_4(const std::vector<MotionRao>& rows, double lpp_m, double ulen_m, double g);

}  // namespace propwave::io
