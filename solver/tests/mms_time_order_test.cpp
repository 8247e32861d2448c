// Leapfrog (kick-drift-kick) order in dt through the real Simulation loop: one particle on a
// forces.spring harmonic oscillator (case V1, part 3).
#include "../../verification/mms/mms_study.hpp"

#include "analysis/order_fit.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

TEST(MmsTimeOrder, LeapfrogIsSecondOrderOnAHarmonicOscillator) {
  std::vector<double> dt, err;
  for (int n : {20, 40, 80, 160}) {
    const auto L = sph::mms::oscillator_level(n);
    dt.push_back(L.dt);
    err.push_back(L.error);
  }
  const auto fit = sph::analysis::fit_order(dt, err);
  // 2 +- 0.1 (verification/mms requirement): the next error term is O(dt^4), ~1e-3 relative at w dt = 0.31 (n = 20).
  EXPECT_NEAR(fit.order, 2.0, 0.1);
}

TEST(MmsTimeOrder, PeriodicBoxRejectsAPeriodThatIsNotWholeSpacings) {
  auto t = std::make_shared<toml::table>(
      toml::parse_file(std::string(SPH_SOURCE_DIR) + "/verification/mms/mms.toml"));
  (*t)["periodic"].as_table()->insert_or_assign("period", toml::array{0.99, 1.0});
  const sph::Scene scene = sph::parse_scene(t, "mms.toml");
  EXPECT_THROW({ sph::Simulation sim(scene); }, sph::InputError);
}
