// Prescribed rigid-body motion of the propeller (method.md step 5 and section 4).
#include <gtest/gtest.h>

#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/kinematics/propeller_motion.hpp"

using namespace propwave;

namespace {
PropellerMotionSpec spec(PitchPivot pivot) {
  PropellerMotionSpec s;
  s.hub_position = {-3.404, 0.0, -0.211};
  s.cg_position = {0.0, 0.0, -0.05};
  s.pivot = pivot;
  s.heave = {0.07, 0.34, 4.36};
  s.pitch = {0.044, 2.62, 4.36};
  s.n_rps = 13.4;
  return s;
}
}  // namespace

TEST(PropellerKinematics, PositivePitchIsBowDown) {
  PropellerMotionSpec s = spec(PitchPivot::propeller);
  const double t = (s.pitch.phase + 0.5 * pi) / s.pitch.omega;  // pitch at its maximum
  const PropellerState st = PropellerKinematics(s).at(t);
  EXPECT_NEAR(st.pitch_rad, s.pitch.amplitude, 1e-12);
  EXPECT_LT(st.shaft_axis().z(), 0.0);  // the shaft, pointing forward, points down
}

TEST(PropellerKinematics, RightHandedTurnsClockwiseSeenFromBehind) {
  PropellerMotionSpec s = spec(PitchPivot::propeller);
  s.heave.amplitude = s.pitch.amplitude = 0.0;
  const PropellerKinematics k(s);
  // Seen from behind looking forward, port (+y) is on the left and z up: clockwise takes a
  // blade from port (left) to the top after a quarter turn.
  const PropellerState st = k.at(0.25 / s.n_rps);
  const Eigen::Vector3d tip = st.blade_to_ship * Eigen::Vector3d(0, 1, 0);
  EXPECT_NEAR(tip.z(), 1.0, 1e-12);
  s.sense = RotationSense::left_handed;
  EXPECT_NEAR((PropellerKinematics(s).at(0.25 / s.n_rps).blade_to_ship * Eigen::Vector3d(0, 1, 0)).z(),
              -1.0, 1e-12);
}

TEST(PropellerKinematics, PropellerPivotMovesHubByHeaveOnly) {
  const PropellerMotionSpec s = spec(PitchPivot::propeller);
  const PropellerKinematics k(s);
  for (double t : {0.0, 0.3, 1.1}) {
    const PropellerState st = k.at(t);
    EXPECT_NEAR(st.hub.z() - s.hub_position.z(), s.heave.value(t), 1e-14);
    EXPECT_NEAR(st.hub.x(), s.hub_position.x(), 1e-14);
  }
}

TEST(PropellerKinematics, CgPivotAddsLeverArmHeave) {
  const PropellerMotionSpec s = spec(PitchPivot::cg);
  const PropellerKinematics k(s);
  const Eigen::Vector3d arm = s.hub_position - s.cg_position;
  for (double t : {0.0, 0.3, 1.1}) {
    const PropellerState st = k.at(t);
    const double th = s.pitch.value(t);
    // Rotation about +y: z' = -x sin(theta) + z cos(theta); small angles give -x_p theta.
    EXPECT_NEAR(st.hub.z(), s.cg_position.z() + s.heave.value(t) - arm.x() * std::sin(th) + arm.z() * std::cos(th), 1e-13);
    EXPECT_NEAR(st.hub.x(), s.cg_position.x() + arm.x() * std::cos(th) + arm.z() * std::sin(th), 1e-13);
  }
}

TEST(PropellerKinematics, VelocitiesMatchFiniteDifferencesOfPositions) {
  for (PitchPivot pivot : {PitchPivot::propeller, PitchPivot::cg}) {
    const PropellerKinematics k(spec(pivot));
    const Eigen::Vector3d p_blade(0.01, 0.09, 0.03);  // a point on a blade
    for (double t : {0.05, 0.71}) {
      const double h = 1e-7;
      const Eigen::Vector3d fd = (k.at(t + h).position_of(p_blade) - k.at(t - h).position_of(p_blade)) / (2 * h);
      const PropellerState st = k.at(t);
      EXPECT_LT((st.velocity_at(st.position_of(p_blade)) - fd).norm(), 1e-5) << to_string(pivot);
    }
  }
}
