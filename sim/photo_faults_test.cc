// The faults painted over the robot camera's photos (photo_faults.h), seen through the real
// renderer and the real detector: glare saturates part of a marker, a shadow darkens part of
// it, a poster shows a marker-like print the detector must not take for a marker (or takes for
// none of the four), a motion blur smears the whole photo; and each leaves the rest alone.
#include "sim/photo_faults.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/markers/detector.h"
#include "sim/sim_robot.h"
#include "sim/world_loader.h"

namespace otslam::sim {
namespace {

// 30 cm off the south wall, facing the east wall's P3 1.5 m ahead (worlds/thesis-arena.yaml).
SimRobot ArenaRobot(const FaultOptions& faults) {
  SimOptions options;
  options.start = {0.5, 0.3, 0.0};
  options.faults = faults;
  return SimRobot(LoadWorld(OTSLAM_SOURCE_DIR "/worlds/thesis-arena.yaml"),
                  LoadRobotModel(OTSLAM_SOURCE_DIR "/robots/k0073.yaml"), options);
}

cv::Mat Photo(const FaultOptions& faults) {
  SimRobot robot = ArenaRobot(faults);
  hal::Result<hal::Photo> photo = robot.camera().Capture();
  EXPECT_TRUE(photo.ok()) << photo.status().ToString();
  return photo.ok() ? photo->image : cv::Mat();
}

std::vector<markers::MarkerDetection> Detect(const cv::Mat& image) {
  SimRobot robot = ArenaRobot({});
  return markers::DetectMarkers(image, robot.camera_model(), markers::DefaultDetectorOptions());
}

// Where P3's square lies in the clean photo: the pixels the faults may change.
cv::Rect P3Square(const cv::Mat& clean) {
  for (const markers::MarkerDetection& d : Detect(clean)) {
    if (d.id != 1) continue;
    std::vector<cv::Point2f> corners;
    for (const Eigen::Vector2d& p : d.points) corners.emplace_back(p.x(), p.y());
    return cv::boundingRect(corners);
  }
  ADD_FAILURE() << "P3 not found in the clean photo";
  return {};
}

int CountAbove(const cv::Mat& grey, int level) {
  cv::Mat mask = grey > level;
  return cv::countNonZero(mask);
}

cv::Mat Grey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

TEST(PhotoFaults, GlareSaturatesPartOfTheMarkerAndNothingElse) {
  const cv::Mat clean = Photo({});
  FaultOptions faults;
  faults.lighting.glare_markers = {"P3"};
  const cv::Mat glared = Photo(faults);
  const cv::Rect square = P3Square(clean);
  ASSERT_FALSE(square.empty());
  const cv::Mat g = Grey(glared)(square), c = Grey(clean)(square);
  EXPECT_GT(CountAbove(g, 250), CountAbove(c, 250) + square.area() / 20);
  // Outside the marker and its margin the photo is the clean one, pixel for pixel.
  cv::Mat outside = cv::Mat::ones(clean.size(), CV_8U);
  const int m = square.width;
  outside(cv::Rect(square.x - m, square.y - m, 3 * m, 3 * m) & cv::Rect({}, clean.size())) = 0;
  cv::Mat differs = Grey(glared) != Grey(clean);
  EXPECT_EQ(cv::countNonZero(differs & outside), 0);
}

TEST(PhotoFaults, ShadowDarkensTheLeftOfTheMarker) {
  const cv::Mat clean = Photo({});
  FaultOptions faults;
  faults.lighting.shadow_markers = {"P3"};
  const cv::Mat shaded = Photo(faults);
  const cv::Rect square = P3Square(clean);
  ASSERT_FALSE(square.empty());
  const cv::Rect left(square.x, square.y, square.width / 4, square.height);
  const cv::Rect right(square.x + 3 * square.width / 4, square.y, square.width / 4, square.height);
  // The left quarter's paper and ink both darker; the right quarter lit as before.
  EXPECT_LT(cv::mean(Grey(shaded)(left))[0], 0.6 * cv::mean(Grey(clean)(left))[0]);
  EXPECT_NEAR(cv::mean(Grey(shaded)(right))[0], cv::mean(Grey(clean)(right))[0], 1.0);
}

// A poster 30 cm to P3's left (north, toward P4), seen 1.5 m away.
FaultOptions WithPoster(Poster::Shape shape) {
  FaultOptions faults;
  faults.posters.push_back({shape, "P3", -0.30, 0.10});
  return faults;
}

TEST(PhotoFaults, AForeignPosterIsAMarkerOfNoneOfTheFourOrderTypes) {
  const cv::Mat photo = Photo(WithPoster(Poster::Shape::kForeign));
  int unknown = 0, known = 0;
  for (const markers::MarkerDetection& d : Detect(photo)) {
    (d.id == markers::kUnknownMarkerId ? unknown : known) += 1;
  }
  EXPECT_EQ(unknown, 1);  // the poster: well formed, but none of the four
  EXPECT_EQ(known, static_cast<int>(Detect(Photo({})).size()));
}

// A play sign's triangle misses the square's centre; a lookalike's six points read as ID 3 but
// its triangle is not ID 3's: the detector takes neither for a marker.
TEST(PhotoFaults, APlaySignAndALookalikeAreNoMarkers) {
  const cv::Mat clean = Photo({});
  for (Poster::Shape shape : {Poster::Shape::kPlay, Poster::Shape::kLookalike}) {
    const cv::Mat photo = Photo(WithPoster(shape));
    cv::Mat differs = Grey(photo) != Grey(clean);
    EXPECT_GT(cv::countNonZero(differs), 200);  // it is in the photo
    EXPECT_EQ(Detect(photo).size(), Detect(clean).size());
  }
}

TEST(PhotoFaults, MotionBlurSmearsThePhoto) {
  const cv::Mat clean = Photo({});
  FaultOptions faults;
  faults.camera.blurred_photo_probability = 1.0;
  faults.camera.blur_length_px = 8.0;
  const cv::Mat blurred = Photo(faults);
  auto sharpness = [](const cv::Mat& image) {
    cv::Mat laplacian;
    cv::Laplacian(Grey(image), laplacian, CV_64F);
    cv::Scalar mean, sd;
    cv::meanStdDev(laplacian, mean, sd);
    return sd[0];
  };
  EXPECT_LT(sharpness(blurred), 0.6 * sharpness(clean));
  EXPECT_NEAR(cv::mean(Grey(blurred))[0], cv::mean(Grey(clean))[0], 1.0);
}

TEST(PhotoFaults, BlurKeepsTheDroppedAndBlackPhotosWhereTheyWere) {
  FaultOptions plain, blurred;
  plain.camera.black_photo_probability = blurred.camera.black_photo_probability = 0.3;
  blurred.camera.blurred_photo_probability = 0.5;
  FaultInjector a(plain, 7), b(blurred, 7);
  int blurs = 0;
  for (int i = 0; i < 200; ++i) {
    EXPECT_EQ(a.NextPhoto(), b.NextPhoto());
    EXPECT_FALSE(a.NextBlur());
    blurs += b.NextBlur().has_value();
  }
  EXPECT_GT(blurs, 70);
  EXPECT_LT(blurs, 130);
}

TEST(PhotoFaults, MarkersTheFaultsNameMustBeTheWorlds) {
  const World world = LoadWorld(OTSLAM_SOURCE_DIR "/worlds/thesis-arena.yaml");
  FaultOptions faults = WithPoster(Poster::Shape::kPlay);
  EXPECT_EQ(CheckFaultsAgainstWorld(faults, world), "");
  faults.lighting.shadow_markers = {"P11"};
  EXPECT_NE(CheckFaultsAgainstWorld(faults, world).find("no marker named 'P11' (for shadow)"),
            std::string::npos);
}

}  // namespace
}  // namespace otslam::sim
