#include "hal/remote/protocol.h"

#include <gtest/gtest.h>

#include <random>

namespace otslam::remote {
namespace {

using namespace std::chrono_literals;

TEST(Seconds, FormatAndParseAreExactInverses) {
  EXPECT_EQ(FormatSeconds(1250ms), "1.250000000");
  EXPECT_EQ(FormatSeconds(hal::Duration(7)), "0.000000007");
  EXPECT_EQ(FormatSeconds(-1500ms), "-1.500000000");
  std::mt19937_64 random(5);
  for (int i = 0; i < 1000; ++i) {
    const hal::Duration d(static_cast<long long>(random() % 100000000000000ull));
    EXPECT_EQ(ParseSeconds(FormatSeconds(d)), d);
  }
}

TEST(Seconds, PeopleMayTypeShortForms) {
  EXPECT_EQ(ParseSeconds("2"), 2s);
  EXPECT_EQ(ParseSeconds("0.5"), 500ms);
  EXPECT_EQ(ParseSeconds("0.123456789"), hal::Duration(123456789));
}

TEST(Seconds, RejectsEverythingElse) {
  for (const char* bad : {"", ".5", "5.", "-1", "+1", "1e3", "0.1234567891", "1,5", "nan", "inf",
                          "0x10", "1 ", "9999999999"}) {
    EXPECT_EQ(ParseSeconds(bad), std::nullopt) << bad;
  }
  EXPECT_EQ(ParseSeconds("11", 10s), std::nullopt);
}

TEST(Real, ShortestRoundTrip) {
  EXPECT_EQ(FormatReal(0.1), "0.1");
  EXPECT_EQ(FormatReal(-1.5707963267948966), "-1.5707963267948966");
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> any(-10, 10);
  for (int i = 0; i < 1000; ++i) {
    const double x = any(random);
    EXPECT_EQ(ParseReal(FormatReal(x)), x);
  }
  for (const char* bad : {"", "nan", "inf", "1.5x", " 1", "--1"}) {
    EXPECT_EQ(ParseReal(bad), std::nullopt) << bad;
  }
}

TEST(Reply, OkFieldsAndErrors) {
  const Reply ok = ParseReply("ok time=1.000000000 m=0.3");
  ASSERT_TRUE(ok.status.ok());
  EXPECT_EQ(*ok.Field("m"), "0.3");
  EXPECT_FALSE(ok.Field("cm").ok());

  std::string line =
      ErrorLine(hal::Status(hal::StatusCode::kInvalidArgument, "forward for 11 s: too\nlong"));
  ASSERT_EQ(line.back(), '\n');
  line.pop_back();
  const Reply refused = ParseReply(line);
  EXPECT_EQ(refused.status.code(), hal::StatusCode::kInvalidArgument);
  EXPECT_EQ(refused.status.message(), "robot: forward for 11 s: too long");

  EXPECT_EQ(ParseReply("{\"version\":2}").status.code(), hal::StatusCode::kUnavailable);
}

TEST(Words, SplitsOnRunsOfBlanks) {
  const auto words = SplitWords("  1 \t 0.5  ");
  ASSERT_EQ(words.size(), 2u);
  EXPECT_EQ(words[0], "1");
  EXPECT_EQ(words[1], "0.5");
}

}  // namespace
}  // namespace otslam::remote
