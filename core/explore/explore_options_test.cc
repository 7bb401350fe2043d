#include "core/explore/explore_options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace otslam::explore {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& yaml) {
  try {
    LoadExploreOptions(io::YamlField::LoadString(yaml, "explore.yaml"));
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ExploreOptions, DefaultsAreTheThesisValues) {
  const ExploreOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  EXPECT_NEAR(o.orientation_deadband_rad, 6.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(o.orientation_turn_s, 0.1);
  EXPECT_EQ(o.lateral_clearance_m, 0.10);
  EXPECT_EQ(o.evasion_distance_m, 0.35);
  EXPECT_EQ(o.evasion_arc_s, 0.5);
  EXPECT_EQ(o.evasion_arcs, 2);
  EXPECT_EQ(o.ultrasonic_threshold_m, 0.30);
  EXPECT_FALSE(o.against_map);  // ours, off unless a config turns it on
  EXPECT_TRUE(std::isinf(o.origin_max_range_m));
  EXPECT_TRUE(std::isinf(o.turn_measure_max_range_m));  // ours: turns measured from any range
  EXPECT_EQ(o.side_look_pan_rad, 0.0);                  // ours, off unless a config turns it on
  EXPECT_EQ(o.evasion_look_repeats, 0);                 // ours, off unless a config turns it on
  EXPECT_EQ(o.pan_end_margin_rad, 0.0);                 // ours, off unless a config turns it on
  EXPECT_TRUE(o.side_look_retake_empty);                // an empty side look retaken as any photo
}

TEST(ExploreOptions, FileOverridesOnlyWhatItNames) {
  const ExploreOptions o = LoadExploreOptions(
      io::YamlField::LoadString("orientation_adjust: {deadband_deg: 4, measure_max_range_m: 2}\n"
                                "evasion: {distance_m: 0.4, look_pan_deg: 0, look_repeats: 2}\n"
                                "side_look: {pan_deg: -60, retake_empty: false}\n"
                                "servo: {end_margin_deg: 5}\n"
                                "advance: {table_m: [[0.2, 0.1], [0.4, 0.2]]}\n"
                                "end: {loop_evasions: 5, "
                                "origin_within_photos: 12}\n"
                                "localise: {heading_gate_deg: 30, "
                                "against_map: true, origin_max_range_m: 2, "
                                "association_gate_per_m2: 0.005}\n",
                                "explore.yaml"));
  EXPECT_NEAR(o.orientation_deadband_rad, 4.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(o.orientation_turn_s, 0.1);
  EXPECT_EQ(o.turn_measure_max_range_m, 2.0);
  EXPECT_EQ(o.evasion_distance_m, 0.4);
  EXPECT_EQ(o.evasion_look_pan_rad, 0.0);
  EXPECT_EQ(o.evasion_look_repeats, 2);
  EXPECT_NEAR(o.pan_end_margin_rad, 5.0 * M_PI / 180.0, 1e-15);
  EXPECT_NEAR(o.side_look_pan_rad, -60.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(o.side_look_every_m, ExploreOptions().side_look_every_m);
  EXPECT_FALSE(o.side_look_retake_empty);
  ASSERT_EQ(o.advance_table.rows.size(), 2u);
  EXPECT_EQ(o.advance_table.rows[1].amount, 0.2);
  EXPECT_EQ(o.loop_evasions, 5);
  EXPECT_EQ(o.origin_within_photos, 12);
  EXPECT_EQ(o.max_photos, ExploreOptions().max_photos);
  EXPECT_NEAR(o.heading_gate_rad, 30.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(o.match_gate_m, 0.15);
  EXPECT_TRUE(o.against_map);
  EXPECT_EQ(o.origin_max_range_m, 2.0);
  EXPECT_EQ(o.association_gate_per_m2, 0.005);
}

TEST(ExploreOptions, BadFilesNameTheField) {
  EXPECT_THAT(ErrorOf("evasion: {distnce_m: 0.4}\n"), HasSubstr("distnce_m"));
  EXPECT_THAT(ErrorOf("evasion:\n  distance_m: -1\n"), HasSubstr("evasion.distance_m"));
  EXPECT_THAT(ErrorOf("advance: {table_m: [[0.1, 0.2], [0.2, 0.1]]}\n"),
              HasSubstr("advance.table_m"));
  EXPECT_THAT(ErrorOf("evasion: {look_pan_deg: 120}\n"), HasSubstr("look_pan_deg"));
  EXPECT_THAT(ErrorOf("orientation_adjust: {measure_max_range_m: 0}\n"),
              HasSubstr("orientation_adjust.measure_max_range_m"));
  EXPECT_THAT(ErrorOf("side_look: {pan_deg: -100}\n"), HasSubstr("side_look.pan_deg"));
  EXPECT_THAT(ErrorOf("side_look: {every_m: -0.1}\n"), HasSubstr("side_look.every_m"));
  EXPECT_THAT(ErrorOf("evasion: {look_repeats: -1}\n"), HasSubstr("evasion.look_repeats"));
  EXPECT_THAT(ErrorOf("evasion: {look_repeats: 1.5}\n"), HasSubstr("evasion.look_repeats"));
  EXPECT_THAT(ErrorOf("servo: {end_margin_deg: 50}\n"), HasSubstr("servo.end_margin_deg"));
  EXPECT_THAT(ErrorOf("servo: {margin_deg: 5}\n"), HasSubstr("margin_deg"));
  EXPECT_THAT(ErrorOf("end: {loop_evasions: 0}\n"), HasSubstr("end.loop_evasions"));
  EXPECT_THAT(ErrorOf("end: {origin_within_photos: 0}\n"), HasSubstr("end.origin_within_photos"));
  EXPECT_THAT(ErrorOf("localise: {heading_gate_deg: 200}\n"),
              HasSubstr("localise.heading_gate_deg"));
  EXPECT_THAT(ErrorOf("localise: {origin_max_range_m: 0}\n"),
              HasSubstr("localise.origin_max_range_m"));
  EXPECT_THAT(ErrorOf("localise: {map_max_gate_m: 0.05}\n"), HasSubstr("max_gate_m"));
}

}  // namespace
}  // namespace otslam::explore
