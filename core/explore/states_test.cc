// The transitions of the thesis's client (section 3.5.3), one by one.
#include "core/explore/states.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace otslam::explore {
namespace {

Facts With(bool Facts::*flag) {
  Facts facts;
  facts.*flag = true;
  return facts;
}

TEST(States, NamesAreTheThesisNames) {
  EXPECT_STREQ(StateName(State::kIn), "C_in");
  EXPECT_STREQ(StateName(State::kA), "C_a");
  EXPECT_STREQ(StateName(State::kM), "C_m");
  EXPECT_STREQ(StateName(State::kFin), "C_fin");
  std::set<std::string> names;
  for (int s = 0; s <= static_cast<int>(State::kFin); ++s) {
    names.insert(StateName(static_cast<State>(s)));
  }
  EXPECT_EQ(names.size(), 15u);
}

TEST(States, PhotoBranchesOnMarkersAndEndsWhenFinished) {
  EXPECT_EQ(Next(State::kIn, Facts{}), State::kA);
  Facts not_ready;
  not_ready.robot_ready = false;
  EXPECT_EQ(Next(State::kIn, not_ready), State::kFin);
  EXPECT_EQ(Next(State::kA, Facts{}), State::kC);
  EXPECT_EQ(Next(State::kA, With(&Facts::markers_in_photo)), State::kB);
  Facts finished = With(&Facts::markers_in_photo);
  finished.finished = true;
  EXPECT_EQ(Next(State::kA, finished), State::kFin);
}

TEST(States, NoMarkersMeansUltrasonicThenAdvanceOrEvade) {
  EXPECT_EQ(Next(State::kC, Facts{}), State::kL);
  EXPECT_EQ(Next(State::kC, With(&Facts::range_too_close)), State::kM);
  EXPECT_EQ(Next(State::kC, With(&Facts::finished)), State::kFin);  // ours: no move after the end
}

TEST(States, MarkersGoThroughAdjustChecksLocalisationAndMap) {
  EXPECT_EQ(Next(State::kB, Facts{}), State::kD);
  EXPECT_EQ(Next(State::kD, Facts{}), State::kE);
  EXPECT_EQ(Next(State::kE, Facts{}), State::kF);
  EXPECT_EQ(Next(State::kE, With(&Facts::orientation_adjust)), State::kJ);
  EXPECT_EQ(Next(State::kF, Facts{}), State::kG);
  EXPECT_EQ(Next(State::kF, With(&Facts::lateral_adjust)), State::kI);
  EXPECT_EQ(Next(State::kG, Facts{}), State::kH);
  EXPECT_EQ(Next(State::kH, Facts{}), State::kK);
}

TEST(States, DecideBetweenAdvanceAndEvasion) {
  EXPECT_EQ(Next(State::kK, Facts{}), State::kL);
  EXPECT_EQ(Next(State::kK, With(&Facts::too_close)), State::kM);
  // Ours: a run whose loop closed at this stop's photos ends here instead of driving on.
  EXPECT_EQ(Next(State::kK, With(&Facts::finished)), State::kFin);
  EXPECT_EQ(Next(State::kK, With(&Facts::range_too_close)), State::kM);
}

TEST(States, EveryMotionReturnsToThePhoto) {
  for (State s : {State::kI, State::kJ, State::kL, State::kM}) {
    EXPECT_EQ(Next(s, Facts{}), State::kA) << StateName(s);
  }
}

TEST(States, HalErrorsEndTheRunFromAnyState) {
  for (int s = 0; s <= static_cast<int>(State::kFin); ++s) {
    EXPECT_EQ(Next(static_cast<State>(s), With(&Facts::hal_error)), State::kFin)
        << StateName(static_cast<State>(s));
  }
}

}  // namespace
}  // namespace otslam::explore
