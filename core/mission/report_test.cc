#include "core/mission/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace otslam::mission {
namespace {

using ::testing::HasSubstr;

RunReport Sample() {
  RunReport r;
  r.scenario = "thesis-test1";
  r.markers_mapped = 13;
  r.images = 40;
  r.completed = true;
  r.end_reason = "loop closed";
  r.joint.ran = true;
  r.joint.iterations = 12;
  Evaluation e;
  e.marker_error_rms_m = 0.01;
  e.marker_error_max_m = 0.06;
  e.extent_m = {1.99, 1.2};
  e.extent_true_m = {2.0, 1.2};
  e.marker_errors = {{0, 1, {0.0, 0.0}, {0.0, 0.0}}, {7, 2, {1.2, 0.5}, {0.03, -0.06}}};
  r.joint.truth = e;
  return r;
}

TEST(Report, JsonHasTheIssuesKeys) {
  const nlohmann::json j = ReportJson(Sample());
  for (const char* key : {"markers_mapped", "markers_true", "images", "collisions", "completed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* method : {"thesis", "joint"}) {
    for (const char* key :
         {"iterations", "rms_initial_px", "rms_final_px", "marker_error_rms_m",
          "marker_error_max_m", "extent_m", "extent_true_m", "ate_m", "seconds"}) {
      EXPECT_TRUE(j[method].contains(key)) << method << "." << key;
    }
  }
  EXPECT_EQ(j["joint"]["extent_m"][0], 1.99);
  ASSERT_EQ(j["joint"]["marker_errors"].size(), 2u);
  EXPECT_EQ(j["joint"]["marker_errors"][1]["key"], 7);
  EXPECT_EQ(j["joint"]["marker_errors"][1]["error_xy_m"][1], -0.06);
}

TEST(Report, MarkdownListsTheJointMapsMarkersOneByOne) {
  EXPECT_THAT(ReportMarkdown(Sample()), HasSubstr("| 7 | 2 | 120.0, 50.0 | 3.0, -6.0 | 6.7 |"));
}

TEST(Report, ExpectationsAreJudgedOnTheJointMap) {
  RunReport r = Sample();
  Expectations expect;
  expect.min_markers = 10;
  expect.max_marker_error_m = 0.05;
  expect.max_extent_error = 0.02;
  CheckExpectations(expect, true, r);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_THAT(r.failures[0], HasSubstr("largest marker error 6.0 cm > 5.0 cm"));
  r.collisions = 2;
  r.completed = false;
  CheckExpectations(expect, true, r);
  EXPECT_EQ(r.failures.size(), 3u);
  EXPECT_THAT(ReportMarkdown(r), HasSubstr("NOT met"));
}

// Errors are measured on matched markers only, so a mis-associated marker fails the map on its
// own, even with small errors elsewhere.
TEST(Report, ASpuriousMarkerFailsTheMap) {
  RunReport r = Sample();
  Expectations expect;
  expect.max_marker_rms_m = 0.02;
  CheckExpectations(expect, true, r);
  EXPECT_TRUE(r.failures.empty());
  r.joint.truth->markers_spurious = 2;
  CheckExpectations(expect, true, r);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_THAT(r.failures[0], HasSubstr("2 map markers lie far from every true marker"));
}

// Two map nodes of one marker (a re-sighting beyond the association gate) make a wrong map even
// when both lie near the truth.
TEST(Report, AMarkerMappedTwiceFailsTheMap) {
  RunReport r = Sample();
  Expectations expect;
  expect.max_marker_rms_m = 0.02;
  r.joint.truth->markers_duplicated = 1;
  CheckExpectations(expect, true, r);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_THAT(r.failures[0],
              HasSubstr("markers mapped twice (two map markers nearest one true marker): 1"));
}

// A fault scenario's run must stop, and for the reason it names.
TEST(Report, AStopMustHaveTheExpectedReason) {
  RunReport r = Sample();
  Expectations expect;
  expect.completed = false;
  expect.stops_because = "camera";
  CheckExpectations(expect, true, r);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0], "the mission completed; expected it to stop because of 'camera'");
  r.completed = false;
  r.end_reason = "budget spent: 150 photos";
  CheckExpectations(expect, true, r);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0],
            "the mission stopped (budget spent: 150 photos), not because of 'camera'");
  r.end_reason = "HAL error during A (camera): timeout: camera: no frame came";
  CheckExpectations(expect, true, r);
  EXPECT_TRUE(r.failures.empty());
  r.collisions = 1;
  CheckExpectations(expect, true, r);
  EXPECT_EQ(r.failures.size(), 1u);  // stopping is no excuse for a collision
}

// The map as built is evaluated in its own column: the joint column holds only the joint map.
TEST(Report, TheMapAsBuiltHasItsOwnColumn) {
  RunReport r = Sample();
  Evaluation mapped;
  mapped.marker_error_rms_m = 0.046;
  mapped.marker_error_max_m = 0.09;
  r.mapped_truth = mapped;
  const std::string md = ReportMarkdown(r);
  EXPECT_THAT(md, HasSubstr("| | as mapped | thesis method | joint BA |"));
  EXPECT_THAT(md, HasSubstr("| marker error RMS (cm) | 4.6 | - | 1.0 |"));
  EXPECT_THAT(md, HasSubstr("| iterations | not run | 12 |"));
  const nlohmann::json j = ReportJson(r);
  EXPECT_EQ(j["mapped"]["marker_error_rms_m"], 0.046);
  EXPECT_EQ(j["joint"]["marker_error_rms_m"], 0.01);
}

TEST(Report, TumLinesAreTimeXYZAndAQuaternion) {
  const std::string tum = TumTrajectory({{1.5, {0.5, 0.25, M_PI / 2}}});
  EXPECT_THAT(tum, HasSubstr("1.500000 0.500000 0.250000 0 0 0 0.707106781 0.707106781\n"));
}

}  // namespace
}  // namespace otslam::mission
