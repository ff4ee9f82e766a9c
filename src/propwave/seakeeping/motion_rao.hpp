#pragma once
// Heave and pitch transfer functions in regular head waves (method.md step 2).
//
// Convention (method.md section 4): the wave elevation at the centre of gravity is
// zeta(t) = zeta_a sin(omega_e t); heave (up) z(t) = z_a sin(omega_e t - phi_h) and pitch
// (bow down) theta(t) = theta_a sin(omega_e t - phi_p). Phases are lags in radians.
// heave_amp = z_a / zeta_a, pitch_amp = theta_a / (k zeta_a).
#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace propwave {

struct MotionRao {
  double lambda_over_L = 0;
  double heave_amp = 0;    // z_a / zeta_a
  double heave_phase = 0;  // phi_h, lag [rad]
  double pitch_amp = 0;    // theta_a / (k zeta_a)
  double pitch_phase = 0;  // phi_p, lag [rad]
};

// Complex amplitude in this convention: x(t) = Im{X e^{i omega_e t}} with X = amp e^{-i phi}.
std::complex<double> to_complex(double amp, double phase_lag);
// Amplitude and lag of a complex amplitude; lag wrapped to (-pi, pi].
std::pair<double, double> from_complex(std::complex<double> x);
double wrap_phase(double phase);

// Amplitude (per unit wave amplitude) and lag of the vertical motion z = heave - x pitch of a
// point x forward of the CG (the propeller: x < 0), for wave number k.
std::pair<double, double> vertical_motion(const MotionRao& r, double wave_number, double x_m);

// Where a case's motions come from (method.md step 2): a table, or a computation.
class MotionSource {
 public:
  virtual ~MotionSource() = default;
  virtual std::string name() const = 0;
  // Transfer functions at lambda/L; throws InputError if lambda/L is outside its range.
  virtual MotionRao at(double lambda_over_L) const = 0;
};

// A table of transfer functions over lambda/L. Amplitudes and (unwrapped) phases are each
// interpolated linearly in lambda/L; lambda/L outside the table is an error, not an
// extrapolation.
class MotionRaoTable final : public MotionSource {
 public:
  MotionRaoTable(std::vector<MotionRao> rows, std::string origin);
  std::string name() const override { return "table"; }
  MotionRao at(double lambda_over_L) const override;
  const std::vector<MotionRao>& rows() const { return rows_; }
  const std::string& origin() const { return origin_; }

 private:
  std::vector<MotionRao> rows_;
  std::string origin_;
};

}  // namespace propwave
