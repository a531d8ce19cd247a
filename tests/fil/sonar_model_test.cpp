// The simulated HC-SR04s (fil/src/sonar_model.h), driven by hand: trigger pulses in AVR
// cycles (16 per us), echo timing, and the check of the firmware's measured echoes.
#include "sonar_model.h"

#include <gtest/gtest.h>

#include "hribench/controller/telemetry.h"

namespace hribench::fil {
namespace {

namespace tm = controller::telemetry;

TEST(SonarModel, FiresOnlyOnATriggerOfAtLeastTenMicroseconds) {
  SonarModel sonar;
  sonar.trigger_rose(2, 1000);
  // 9.9375 us: too short
  EXPECT_FALSE(sonar.fires(2, 1000 + 159));
  // 10 us
  EXPECT_TRUE(sonar.fires(2, 1000 + 160));
  // another sensor's trigger rose at cycle 0 long ago
  EXPECT_TRUE(sonar.fires(4, 5000));
}

TEST(SonarModel, IgnoresTriggersWhileAnEchoIsUnderWay) {
  SonarModel sonar;
  sonar.trigger_rose(0, 0);
  ASSERT_TRUE(sonar.fires(0, 200));
  // burst 0.2 ms = 3200 cycles; 580 us high (10 cm) = 9280 cycles
  EXPECT_EQ(sonar.start_echo(0, 0.0002, 580), 3200u);
  EXPECT_EQ(sonar.echo_high_cycles(), 580u * 16u);
  EXPECT_TRUE(sonar.busy());
  EXPECT_EQ(sonar.echo_sensor(), 0);
  sonar.trigger_rose(1, 1000);
  EXPECT_FALSE(sonar.fires(1, 2000));
  sonar.end_echo();
  EXPECT_FALSE(sonar.busy());
  EXPECT_TRUE(sonar.fires(1, 2000));
}

TEST(SonarModel, FirmwareEchoAgreesWithinTwentyMicroseconds) {
  SonarModel sonar;
  sonar.start_echo(3, 0.0, 1000);
  sonar.end_echo();
  EXPECT_TRUE(sonar.agrees(3, 1000));
  EXPECT_TRUE(sonar.agrees(3, 1020));
  EXPECT_TRUE(sonar.agrees(3, 980));
  EXPECT_FALSE(sonar.agrees(3, 1021));
  EXPECT_FALSE(sonar.agrees(3, 979));
  EXPECT_FALSE(sonar.agrees(3, tm::kEchoNone));
}

TEST(SonarModel, NoEchoAgreesOnlyWithNoEcho) {
  SonarModel sonar;
  // the module's no-echo pulse, 38 ms, is "none" in a Ping frame
  sonar.start_echo(5, 0.0, 38000);
  sonar.end_echo();
  EXPECT_TRUE(sonar.agrees(5, tm::kEchoNone));
  EXPECT_FALSE(sonar.agrees(5, 29999));
}

}  // namespace
}  // namespace hribench::fil
