// The controller service's FallbackLog: the first switch between the learned compensation
// and the base law is always logged, later ones at most once per interval of flight time,
// and a logged line says how many it stands for.
#include <gtest/gtest.h>

#include "../../services/controller/fallback_log.hpp"

namespace tf::controller {
namespace {

TEST(FallbackLog, FlappingAt10HzGetsOneLinePerSecond) {
  FallbackLog log(0.002, 1.0);  // 500 Hz, one line per second of flight at most
  int lines = 0;
  // A switch every 50 steps (0.1 s) for 10 s.
  for (std::uint64_t step = 1000; step < 6000; step += 50) lines += log.switched(step) ? 1 : 0;
  EXPECT_EQ(lines, 10);
  EXPECT_EQ(log.unlogged(), 90u);
}

TEST(FallbackLog, ALoggedLineCarriesTheSkippedCountOnce) {
  FallbackLog log(0.02, 1.0);  // 50 Hz
  EXPECT_TRUE(log.switched(10));
  EXPECT_EQ(log.skipped_suffix(), "");
  EXPECT_FALSE(log.switched(20));
  EXPECT_FALSE(log.switched(30));
  EXPECT_TRUE(log.switched(60));  // 50 steps = 1 s after the first line
  EXPECT_EQ(log.skipped_suffix(), " (2 switch(es) since the previous line not logged)");
  EXPECT_EQ(log.skipped_suffix(), "");
}

TEST(FallbackLog, SwitchesFarApartAreEachLogged) {
  FallbackLog log(0.002, 1.0);
  for (std::uint64_t step = 0; step < 50000; step += 5000) EXPECT_TRUE(log.switched(step)) << step;
  EXPECT_EQ(log.unlogged(), 0u);
}

}  // namespace
}  // namespace tf::controller
