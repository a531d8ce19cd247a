// Track files: the strict reader's messages and the alignment rule.
#include "hribench/lab/track.h"

#include <gtest/gtest.h>

#include "hribench/core/csv.h"
#include "test_support.h"

namespace hribench::lab {
namespace {

// the message reading `text` as a track gives ("" when it reads)
std::string error_of(const std::string& text) {
  const auto dir = test_support::fresh_dir("track");
  test_support::write(dir / "t.csv", text);
  try {
    read_track_csv(dir / "t.csv", 0.0);
  } catch (const core::CsvError& e) {
    const std::string m = e.what();
    return m.substr(m.find("t.csv"));
  }
  return "";
}

TEST(Track, ReadsBodiesAndAlignsByTheOffset) {
  const auto dir = test_support::fresh_dir("track-ok");
  test_support::write(dir / "t.csv",
                      "t_s,body,x_m,y_m\n1.0,robot,0,0\n1.0,person1,2,0\n2.0,person1,1,0\n"
                      "3.0,robot,0.2,0\n");
  const Track t = read_track_csv(dir / "t.csv", 1.0);
  ASSERT_TRUE(t.robot);
  ASSERT_EQ(t.people.size(), 1u);
  EXPECT_EQ(t.people[0].t_s, (std::vector<double>{0.0, 1.0}));  // 1.0 s in the file is Start
  EXPECT_NEAR(t.people[0].position_at(0.5).x(), 1.5, 1e-12);
  EXPECT_NEAR(t.people[0].position_at(-1.0).x(), 2.0, 1e-12);  // before: stands at the first
  EXPECT_NEAR(t.robot->position_at(1.0).x(), 0.1, 1e-12);

  // as the simulator's legs: the same positions
  const sim::HumanTrack legs(human_spec(t.people[0], 0.2));
  size_t hint = 0;
  EXPECT_NEAR(legs.position_at(0.25, &hint).x(), 1.75, 1e-9);
  EXPECT_NEAR(legs.position_at(5.0, &hint).x(), 1.0, 1e-9);
}

TEST(Track, BadFilesNameFileLineAndColumn) {
  EXPECT_EQ(error_of("t_s,body,x_m\n0,robot,1\n"),
            "t.csv:1:1: no column 'y_m' in the header, a track file has columns t_s,body,x_m,y_m "
            "(columns: t_s, body, x_m)")
      << error_of("t_s,body,x_m\n0,robot,1\n");
  EXPECT_EQ(error_of("t_s,body,x_m,y_m\n0,robot,0,0\n0,persn1,1,1\n"),
            "t.csv:3:3: body 'persn1' is not robot or person1, person2, ...");
  EXPECT_EQ(error_of("t_s,body,x_m,y_m\n0,person2,1,1\n"),
            "t.csv:2:3: person2 without person1 (number people from 1)");
  EXPECT_EQ(error_of("t_s,body,x_m,y_m\n1,robot,0,0\n1,robot,0,0\n"),
            "t.csv:3:1: t_s 1 does not come after the previous sample of robot");
  EXPECT_NE(error_of("t_s,body,x_m,y_m\n0,robot,zero,0\n").find("t.csv:2:9:"), std::string::npos)
      << error_of("t_s,body,x_m,y_m\n0,robot,zero,0\n");
  EXPECT_EQ(error_of("t_s,body,x_m,y_m\n"), "t.csv:1:1: no samples after the header");
}

}  // namespace
}  // namespace hribench::lab
