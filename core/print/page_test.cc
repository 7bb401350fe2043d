#include "core/print/page.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace otslam::print {
namespace {

using ::testing::HasSubstr;

// The quiet zone's outer box of a printed marker: left, top, right, bottom.
Eigen::Vector4d QuietBox(const PrintedMarker& m) {
  const double q = m.geometry.quiet_zone_m, s = m.geometry.side_m;
  return {m.square_origin.x() - q, m.square_origin.y() - q, m.square_origin.x() + s + q,
          m.square_origin.y() + s + q};
}

void ExpectInsidePage(const Page& page, const Eigen::Vector4d& box) {
  EXPECT_GT(box[0], 0.005);
  EXPECT_GT(box[1], 0.005);
  EXPECT_LT(box[2], page.width_m - 0.005);
  EXPECT_LT(box[3], page.height_m - 0.005);
}

// Every text line starts below some quiet zone's cut marks and overlaps none of the boxes.
void ExpectLabelsOutsideQuietZones(const Page& page) {
  for (const PrintedText& text : page.texts) {
    const double top = text.anchor.y() - text.font_size_m;  // above the tallest glyph
    for (const PrintedMarker& marker : page.markers) {
      const Eigen::Vector4d box = QuietBox(marker);
      const bool beside = text.anchor.y() + 0.3 * text.font_size_m < box[1] || top > box[3] + 0.004;
      EXPECT_TRUE(beside) << "'" << text.text << "' reaches into marker " << marker.id
                          << "'s quiet zone or its cut marks";
    }
  }
}

TEST(Page, FormatsMillimetres) {
  EXPECT_EQ(FormatMillimetres(0.1), "100 mm");
  EXPECT_EQ(FormatMillimetres(0.0075), "7.5 mm");
  EXPECT_EQ(FormatMillimetres(0.025), "25 mm");
}

TEST(Page, SingleMarkerHasItsIdAndSizeBelowTheQuietZone) {
  const Page page = SingleMarkerPage(3, markers::DefaultMarkerGeometry());
  ASSERT_EQ(page.markers.size(), 1u);
  EXPECT_EQ(page.markers[0].id, 3);
  ExpectInsidePage(page, QuietBox(page.markers[0]));
  ASSERT_GE(page.texts.size(), 2u);
  EXPECT_EQ(page.texts[0].text, "otslam marker 3");
  EXPECT_EQ(page.texts[1].text, "black square 100 mm, quiet zone 25 mm");
  ExpectLabelsOutsideQuietZones(page);
}

TEST(Page, SheetHoldsAllFourMarkersOnA4WithoutOverlap) {
  Page page;
  std::string error;
  ASSERT_TRUE(MarkerSheetPage({0.06, 0.015}, &page, &error)) << error;
  EXPECT_DOUBLE_EQ(page.width_m, kA4Width);
  EXPECT_DOUBLE_EQ(page.height_m, kA4Height);
  ASSERT_EQ(page.markers.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(page.markers[i].id, i + 1);
    const Eigen::Vector4d a = QuietBox(page.markers[i]);
    ExpectInsidePage(page, a);
    for (int j = 0; j < i; ++j) {
      const Eigen::Vector4d b = QuietBox(page.markers[j]);
      const bool apart = a[0] > b[2] || b[0] > a[2] || a[1] > b[3] || b[1] > a[3];
      EXPECT_TRUE(apart) << "markers " << i + 1 << " and " << j + 1 << " overlap";
    }
  }
  ExpectLabelsOutsideQuietZones(page);
}

TEST(Page, SheetRefusesMarkersThatDoNotFitAndNamesTheLargest) {
  Page page;
  std::string error;
  EXPECT_FALSE(MarkerSheetPage(markers::DefaultMarkerGeometry(), &page, &error));
  EXPECT_THAT(error, HasSubstr("100 mm squares and 25 mm quiet zones do not fit on A4"));
  const double largest = LargestSheetSquare(0.025);
  EXPECT_THAT(error, HasSubstr(FormatMillimetres(largest)));
  EXPECT_TRUE(MarkerSheetPage({largest, 0.025}, &page, &error)) << error;
  EXPECT_FALSE(MarkerSheetPage({largest + 0.001, 0.025}, &page, &error));
}

TEST(Page, ThesisChessboardFitsA4Landscape) {
  Page page;
  std::string error;
  ASSERT_TRUE(ChessboardPage(8, 6, 0.025, &page, &error)) << error;
  EXPECT_DOUBLE_EQ(page.width_m, kA4Height);  // landscape
  ASSERT_EQ(page.chessboards.size(), 1u);
  const PrintedChessboard& board = page.chessboards[0];
  EXPECT_GT(board.origin.y(), 0.009);  // margin and white border above
  EXPECT_NEAR(board.origin.x() * 2 + 9 * 0.025, page.width_m, 1e-12);  // centred
  ASSERT_EQ(page.texts.size(), 2u);
  EXPECT_THAT(page.texts[1].text, HasSubstr("otslam calibrate --board 8x6 --square 0.025"));
  EXPECT_GT(page.texts[0].anchor.y() - page.texts[0].font_size_m, board.origin.y() + 0.175);
  EXPECT_LT(page.texts[1].anchor.y(), page.height_m - 0.006);

  EXPECT_FALSE(ChessboardPage(8, 6, 0.04, &page, &error));
  EXPECT_THAT(error, HasSubstr("does not fit on A4; the largest square that fits is"));
}

}  // namespace
}  // namespace otslam::print
