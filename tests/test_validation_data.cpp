// Validation against reference data in ../shared/data.
#include <gtest/gtest.h>

#include "propwave/io/csv.hpp"
#include "propwave/io/tables.hpp"
#include "test_support.hpp"

using namespace propwave;
using namespace propwave::test;

// The shipped KP505 table (examples/kcs_kp505/kp505_openwater.csv) is a cubic fit of the
// digitised curve (tools/resample_openwater.py). It must agree with every digitised point
// within the digitising accuracy, +-0.005 in KT and 10KQ
// (../shared/data/propellers/README.md).
TEST(Validation, ShippedKp505TableAgreesWithDigitisedCurve) {
  const auto ref = io::read_csv(shared_dir() / "data/propellers/kp505_openwater_d250.csv");
  const OpenWaterCurve shipped = io::read_open_water_csv(example_dir() / "kp505_openwater.csv");
  const auto J = ref.column("J"), KT = ref.column("KT"), KQ10 = ref.column("10KQ");
  for (std::size_t i = 0; i < J.size(); ++i) {
    EXPECT_NEAR(shipped.KT(J[i]), KT[i], 0.005) << "J = " << J[i];
    EXPECT_NEAR(10 * shipped.KQ(J[i]), KQ10[i], 0.005) << "J = " << J[i];
  }
}
