// Measures printed pages in pixels: the PNG straight from cairo, and the PDF and SVG files
// rasterised by independent renderers (poppler's pdftoppm, librsvg's rsvg-convert) at a known
// resolution, so the true scale of the files a user prints is checked, not only our raster.
#include "core/print/page_render.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/markers/detector.h"

namespace otslam::print {
namespace {

namespace fs = std::filesystem;

constexpr double kMetresPerInch = 0.0254;

// Page metres to OpenCV pixel coordinates (pixel centres at integers).
Eigen::Vector2d ToPixel(const Eigen::Vector2d& metres, double pixels_per_metre) {
  return metres * pixels_per_metre - Eigen::Vector2d(0.5, 0.5);
}

// Intensity moments of darkness (0 white .. 1 black) over an image region.
cv::Moments DarknessMoments(const cv::Mat& region) {
  cv::Mat darkness;
  region.convertTo(darkness, CV_32F, -1.0 / 255, 1.0);
  return cv::moments(darkness);
}

// Checks one printed marker in a raster: the black square's width, height and centre, the
// white triangle's area and centroid (its intensity moments), a probe just inside and just
// outside each triangle vertex, and a clean quiet zone.
// Exact renderers (cairo, librsvg) agree with the layout to 0.01 px; `snap_px` allows for those
// that snap rectangle edges to the pixel grid.
void ExpectMarkerInRaster(const cv::Mat& grey, const PrintedMarker& marker, double dpi,
                          const std::string& what, double snap_px = 0.0) {
  SCOPED_TRACE(what + ", marker " + std::to_string(marker.id));
  const double ppm = dpi / kMetresPerInch;
  const double side_px = marker.geometry.side_m * ppm;
  const double quiet_px = marker.geometry.quiet_zone_m * ppm;
  const Eigen::Vector2d corner = ToPixel(marker.square_origin, ppm);  // model (0,0)
  const double model_to_px = side_px / markers::kModelSide;
  auto model_pixel = [&](const Eigen::Vector2d& m) {
    return Eigen::Vector2d(corner + m * model_to_px);
  };
  const markers::ModelPoints& model = markers::MarkerModelPoints(marker.id);
  const Eigen::Vector2d centre(markers::kModelSide / 2, markers::kModelSide / 2);
  const Eigen::Vector2d triangle[3] = {model[2], model[3], centre};

  // A row and a column through the square that miss the triangle.
  double min_y = 255, max_y = 0, min_x = 255, max_x = 0;
  for (const auto& v : triangle) {
    min_x = std::min(min_x, v.x()), max_x = std::max(max_x, v.x());
    min_y = std::min(min_y, v.y()), max_y = std::max(max_y, v.y());
  }
  const double free_y = min_y > 255 - max_y ? min_y / 2 : (max_y + 255) / 2;
  const double free_x = min_x > 255 - max_x ? min_x / 2 : (max_x + 255) / 2;
  const int row = static_cast<int>(std::lround(model_pixel({0, free_y}).y()));
  const int col = static_cast<int>(std::lround(model_pixel({free_x, 0}).x()));
  // Darkness (0 white .. 1 black) along that row and column, from quiet zone to quiet zone.
  const int from_x = static_cast<int>(corner.x() - quiet_px / 2);
  const int from_y = static_cast<int>(corner.y() - quiet_px / 2);
  const int span = static_cast<int>(side_px + quiet_px);
  const cv::Moments across = DarknessMoments(grey(cv::Rect(from_x, row, span, 1)));
  const cv::Moments down = DarknessMoments(grey(cv::Rect(col, from_y, 1, span)));
  const Eigen::Vector2d square_centre = model_pixel(centre);
  EXPECT_NEAR(across.m00, side_px, 0.05 + snap_px);
  EXPECT_NEAR(down.m00, side_px, 0.05 + snap_px);
  EXPECT_NEAR(from_x + across.m10 / across.m00, square_centre.x(), 0.05 + snap_px / 2);
  EXPECT_NEAR(from_y + down.m01 / down.m00, square_centre.y(), 0.05 + snap_px / 2);

  // The triangle's whiteness moments over the square's inside (3 px clear of its edges).
  const cv::Rect inside(static_cast<int>(corner.x()) + 3, static_cast<int>(corner.y()) + 3,
                        static_cast<int>(side_px) - 5, static_cast<int>(side_px) - 5);
  cv::Mat whiteness;
  grey(inside).convertTo(whiteness, CV_32F, 1.0 / 255);
  const cv::Moments white = cv::moments(whiteness);
  const double area = white.m00;
  const Eigen::Vector2d moment(white.m10 + inside.x * area, white.m01 + inside.y * area);
  const Eigen::Vector2d a = model_pixel(triangle[0]), b = model_pixel(triangle[1]),
                        v = model_pixel(triangle[2]);
  const double expected_area = std::abs((b - a).x() * (v - a).y() - (b - a).y() * (v - a).x()) / 2;
  const Eigen::Vector2d centroid = (a + b + v) / 3;
  EXPECT_NEAR(area / expected_area, 1.0, 0.005);
  EXPECT_NEAR((moment / area - centroid).norm(), 0.0, 0.2);
  for (const Eigen::Vector2d& vertex : {a, b, v}) {
    const Eigen::Vector2d inward = (centroid - vertex).normalized() * 4.0;
    const Eigen::Vector2d in = vertex + inward, out = vertex - inward;
    EXPECT_GT(grey.at<uint8_t>(static_cast<int>(std::lround(in.y())),
                               static_cast<int>(std::lround(in.x()))),
              200)
        << "inside vertex " << vertex.transpose();
    EXPECT_LT(grey.at<uint8_t>(static_cast<int>(std::lround(out.y())),
                               static_cast<int>(std::lround(out.x()))),
              55)
        << "outside vertex " << vertex.transpose();
  }

  // The quiet zone is white all round: no label, cut mark or neighbour reaches into it.
  const cv::Rect box(static_cast<int>(std::ceil(corner.x() - quiet_px + 1)),
                     static_cast<int>(std::ceil(corner.y() - quiet_px + 1)),
                     static_cast<int>(side_px + 2 * quiet_px - 3),
                     static_cast<int>(side_px + 2 * quiet_px - 3));
  cv::Mat quiet = grey(box).clone();
  quiet(cv::Rect(static_cast<int>(quiet_px - 3), static_cast<int>(quiet_px - 3),
                 static_cast<int>(side_px + 4), static_cast<int>(side_px + 4)))
      .setTo(255);
  double darkest = 0;
  cv::minMaxLoc(quiet, &darkest);
  EXPECT_GE(darkest, 250);
}

// Dark pixels (text) inside a region of the page, metres.
int DarkPixelsIn(const cv::Mat& grey, double dpi, double left, double top, double right,
                 double bottom) {
  const double ppm = dpi / kMetresPerInch;
  const cv::Rect area(static_cast<int>(left * ppm), static_cast<int>(top * ppm),
                      static_cast<int>((right - left) * ppm),
                      static_cast<int>((bottom - top) * ppm));
  cv::Mat dark;
  cv::compare(grey(area), 128, dark, cv::CMP_LT);
  return cv::countNonZero(dark);
}

fs::path TempFile(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("otslam_print_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// Runs an external rasteriser and reads its grey PNG.
cv::Mat RunRasteriser(const std::string& command, const fs::path& png) {
  const int status = std::system((command + " 2>&1").c_str());
  EXPECT_EQ(status, 0) << command << " (tools/setup.sh installs poppler-utils, librsvg2-bin)";
  return cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
}

TEST(PageRender, FormatComesFromTheExtension) {
  PageFormat format;
  std::string error;
  ASSERT_TRUE(PageFormatFromPath("a/marker.PDF", &format, &error));
  EXPECT_EQ(format, PageFormat::kPdf);
  ASSERT_TRUE(PageFormatFromPath("marker.svg", &format, &error));
  EXPECT_EQ(format, PageFormat::kSvg);
  ASSERT_TRUE(PageFormatFromPath("marker.png", &format, &error));
  EXPECT_EQ(format, PageFormat::kPng);
  EXPECT_FALSE(PageFormatFromPath("marker.jpg", &format, &error));
  EXPECT_NE(error.find("must end in .pdf or .svg"), std::string::npos) << error;
}

TEST(PageRender, RasterOfEachMarkerMatchesTheModel) {
  for (int id = 1; id <= markers::kNumMarkerIds; ++id) {
    const Page page = SingleMarkerPage(id, markers::DefaultMarkerGeometry());
    const cv::Mat grey = RasterisePage(page, 150);
    EXPECT_EQ(grey.cols, static_cast<int>(std::ceil(page.width_m * 150 / kMetresPerInch - 1e-6)));
    ExpectMarkerInRaster(grey, page.markers[0], 150, "cairo raster");
    // The label is there, below the quiet zone.
    const double below = page.markers[0].square_origin.y() + 0.125;
    EXPECT_GT(DarkPixelsIn(grey, 150, 0, below, page.width_m, page.height_m), 500);
  }
}

TEST(PageRender, PngFileIsTheRaster) {
  const Page page = SingleMarkerPage(2, {0.05, 0.01});
  const fs::path file = TempFile("marker.png");
  WritePage(page, PageFormat::kPng, file, 150);
  const cv::Mat read = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(read.empty());
  EXPECT_EQ(read.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(read, RasterisePage(page, 150), cv::NORM_INF), 0.0);
  fs::remove_all(file.parent_path());
}

TEST(PageRender, PdfPrintsAtTrueScale) {
  Page sheet;
  ASSERT_TRUE(MarkerSheetPage({0.06, 0.015}, &sheet, nullptr));
  const fs::path pdf = TempFile("sheet.pdf");
  WritePage(sheet, PageFormat::kPdf, pdf);
  const fs::path base = pdf.parent_path() / "sheet_raster";
  const cv::Mat grey =
      RunRasteriser("pdftoppm -r 200 -gray -png -singlefile " + pdf.string() + " " + base.string(),
                    base.string() + ".png");
  ASSERT_FALSE(grey.empty());
  EXPECT_NEAR(grey.cols, kA4Width * 200 / kMetresPerInch, 1.0);
  EXPECT_NEAR(grey.rows, kA4Height * 200 / kMetresPerInch, 1.0);
  for (const PrintedMarker& marker : sheet.markers) {
    // poppler snaps axis-aligned edges to whole pixels: up to half a pixel each side.
    ExpectMarkerInRaster(grey, marker, 200, "pdf", 1.0);
  }
  fs::remove_all(pdf.parent_path());
}

TEST(PageRender, SvgPrintsAtTrueScale) {
  const Page page = SingleMarkerPage(4, {0.08, 0.02});
  const fs::path svg = TempFile("marker.svg");
  WritePage(page, PageFormat::kSvg, svg);
  const fs::path png = svg.parent_path() / "svg_raster.png";
  const cv::Mat grey = RunRasteriser(
      "rsvg-convert --dpi-x 200 --dpi-y 200 -b white -o " + png.string() + " " + svg.string(), png);
  ASSERT_FALSE(grey.empty());
  EXPECT_NEAR(grey.cols, page.width_m * 200 / kMetresPerInch, 1.0);
  ExpectMarkerInRaster(grey, page.markers[0], 200, "svg");
  fs::remove_all(svg.parent_path());
}

TEST(PageRender, ChessboardCornersAreWhereTheLayoutSays) {
  Page page;
  ASSERT_TRUE(ChessboardPage(8, 6, 0.025, &page, nullptr));
  constexpr double kDpi = 100;
  const cv::Mat grey = RasterisePage(page, kDpi);
  std::vector<cv::Point2f> corners;
  ASSERT_TRUE(cv::findChessboardCorners(grey, {8, 6}, corners));
  cv::cornerSubPix(grey, corners, {5, 5}, {-1, -1},
                   {cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3});
  const double ppm = kDpi / kMetresPerInch;
  const PrintedChessboard& board = page.chessboards[0];
  // The detector may number the corners from either end; compare as a set of grid positions.
  for (const cv::Point2f& found : corners) {
    const Eigen::Vector2d metres =
        (Eigen::Vector2d(found.x, found.y) + Eigen::Vector2d(0.5, 0.5)) / ppm - board.origin;
    const Eigen::Vector2d cell = metres / board.square_m;
    EXPECT_NEAR(cell.x(), std::round(cell.x()), 0.02) << "corner " << found;
    EXPECT_NEAR(cell.y(), std::round(cell.y()), 0.02) << "corner " << found;
    EXPECT_GE(std::round(cell.x()), 1);
    EXPECT_LE(std::round(cell.x()), 8);
    EXPECT_GE(std::round(cell.y()), 1);
    EXPECT_LE(std::round(cell.y()), 6);
  }
}

// The detector, shown a raster of the printed sheet straight on, finds the four markers where the
// layout put them and nothing else: labels and cut marks never pass for a marker.
TEST(PageRender, DetectorFindsThePrintedMarkersAndNothingElse) {
  Page sheet;
  ASSERT_TRUE(MarkerSheetPage({0.06, 0.015}, &sheet, nullptr));
  constexpr double kDpi = 80;
  const cv::Mat grey = RasterisePage(sheet, kDpi);
  camera::CameraModel camera;  // a distortion-free pinhole of the raster's size
  camera.width = grey.cols;
  camera.height = grey.rows;
  camera.fx = camera.fy = 1000;
  camera.cx = (grey.cols - 1) / 2.0;
  camera.cy = (grey.rows - 1) / 2.0;
  markers::DetectorOptions options = markers::DefaultDetectorOptions();
  options.marker_side_m = 0.06;
  const auto detections = markers::DetectMarkers(grey, camera, options);
  ASSERT_EQ(detections.size(), 4u);
  const double ppm = kDpi / kMetresPerInch;
  for (const PrintedMarker& printed : sheet.markers) {
    const markers::MarkerDetection* match = nullptr;
    for (const auto& d : detections) {
      if (d.id == printed.id) match = &d;
    }
    ASSERT_NE(match, nullptr) << "marker " << printed.id;
    const markers::ModelPoints& model = markers::MarkerModelPoints(printed.id);
    for (int i = 0; i < markers::kPointsPerMarker; ++i) {
      const Eigen::Vector2d expected = ToPixel(
          printed.square_origin + model[i] * (printed.geometry.side_m / markers::kModelSide), ppm);
      // Half a pixel: this checks that the print is what the detector expects; the detector's
      // own accuracy is measured in its tests.
      EXPECT_LT((match->points[i] - expected).norm(), 0.5)
          << "marker " << printed.id << " point " << i;
    }
  }
}

}  // namespace
}  // namespace otslam::print
