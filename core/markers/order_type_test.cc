#include "core/markers/order_type.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>

namespace otslam::markers {
namespace {

// Thesis section 2.2, checked against Table 2.1.
const std::array<OrderTypeVector, kNumMarkerIds> kThesisMinimalVectors = {{
    {4, 3, 2, 1, 0, 1, 2, 4, 3, 1, 3, 2, 2, 1, 4},
    {4, 3, 2, 1, 0, 2, 1, 4, 3, 2, 3, 2, 2, 1, 4},
    {4, 3, 2, 1, 0, 1, 3, 4, 2, 2, 3, 1, 2, 3, 4},
    {4, 3, 2, 1, 0, 1, 3, 4, 2, 3, 2, 1, 3, 3, 4},
}};

TEST(OrderType, ThesisMinimalVectorsOfAllFourMarkers) {
  for (int id = 1; id <= kNumMarkerIds; ++id) {
    const auto canonical = CanonicalOrderType(MarkerModelPoints(id));
    ASSERT_TRUE(canonical.has_value());
    EXPECT_EQ(canonical->vector, kThesisMinimalVectors[id - 1]) << "marker " << id;
    // The ID values the thesis reads at indices 8 and 9 are distinct.
    for (int other = 1; other < id; ++other) {
      const auto& a = kThesisMinimalVectors[id - 1];
      const auto& b = kThesisMinimalVectors[other - 1];
      EXPECT_FALSE(a[8] == b[8] && a[9] == b[9]);
    }
  }
}

TEST(OrderType, ThesisCandidateVectorsOfMarkerOne) {
  const std::vector<OrderTypeVector> expected = {
      {4, 3, 2, 1, 0, 1, 2, 4, 3, 1, 3, 2, 2, 1, 4},
      {4, 3, 2, 1, 0, 4, 2, 1, 3, 3, 2, 4, 3, 2, 1},
      {4, 3, 2, 1, 0, 4, 3, 2, 1, 2, 3, 4, 3, 2, 3},
      {4, 3, 2, 1, 0, 2, 3, 4, 1, 3, 2, 2, 3, 3, 4},
  };
  const auto candidates = CandidateOrderTypes(MarkerModelPoints(1));
  ASSERT_EQ(candidates.size(), 4u);  // the square's corners are the hull
  std::vector<OrderTypeVector> got;
  for (const auto& c : candidates) {
    got.push_back(c.vector);
    EXPECT_EQ(c.vector[0], 4);  // first row decreasing: 4 3 2 1 0
    EXPECT_EQ(c.vector[4], 0);
  }
  std::vector<OrderTypeVector> want = expected;
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
}

TEST(OrderType, LambdaMatrixIsAntisymmetricInCounts) {
  const LambdaMatrix lambda = ComputeLambdaMatrix(MarkerModelPoints(3));
  for (int i = 0; i < kPointsPerMarker; ++i) {
    EXPECT_EQ(lambda[i][i], 0);
    for (int j = 0; j < kPointsPerMarker; ++j) {
      if (i == j) continue;
      EXPECT_EQ(lambda[i][j], kPointsPerMarker - 2 - lambda[j][i]);
    }
  }
}

TEST(OrderType, ModelsIdentifyThemselvesWithIdentityLabels) {
  for (int id = 1; id <= kNumMarkerIds; ++id) {
    const auto identity = IdentifyMarker(MarkerModelPoints(id));
    ASSERT_TRUE(identity.has_value());
    EXPECT_EQ(identity->id, id);
    for (int l = 0; l < kPointsPerMarker; ++l) EXPECT_EQ(identity->point_for_label[l], l);
    // The minimum is reached from one hull point only, so the labels are unambiguous.
    int minima = 0;
    for (const auto& c : CandidateOrderTypes(MarkerModelPoints(id))) {
      minima += c.vector == identity->vector;
    }
    EXPECT_EQ(minima, 1) << "marker " << id;
  }
}

TEST(OrderType, CollinearPointsAreRejected) {
  PointSet points = MarkerModelPoints(1);
  points[2] = {127.5, 0.0};  // on the line through corners 0 and 1
  EXPECT_FALSE(InGeneralPosition(points));
  EXPECT_FALSE(IdentifyMarker(points).has_value());
}

TEST(OrderType, OtherOrderTypeIsUnknownMarker) {
  PointSet points = MarkerModelPoints(1);
  points[2] = {200, 230};  // inner points moved to another cell of the arrangement
  points[3] = {30, 170};
  const auto identity = IdentifyMarker(points);
  ASSERT_TRUE(identity.has_value());
  EXPECT_EQ(identity->id, kUnknownMarkerId);
}

// A random projective map that keeps orientation on the model square, built as translation *
// (rotation, scale, anisotropy, shear) * perspective: each factor has a positive determinant and
// the perspective part keeps w > 0 on the square. Optionally followed by a mirror.
Eigen::Matrix3d RandomHomography(std::mt19937& rng, bool mirror) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::Matrix3d perspective = Eigen::Matrix3d::Identity();
  perspective(2, 0) = 0.0015 * unit(rng);  // |w - 1| <= 0.0015 * 255 * 2 < 1
  perspective(2, 1) = 0.0015 * unit(rng);
  Eigen::Matrix2d shear;
  shear << 1.0 + 0.4 * unit(rng), 0.3 * unit(rng), 0.0, 1.0;
  Eigen::Matrix3d affine = Eigen::Matrix3d::Identity();
  // Two statements: the operands of one * may be drawn in either order (arm64 and x86 differ).
  const double angle = M_PI * unit(rng);
  const double scale = 1.0 + 0.5 * unit(rng);
  affine.topLeftCorner<2, 2>() = Eigen::Rotation2Dd(angle).toRotationMatrix() * scale * shear;
  affine(0, 2) = 500 * unit(rng);
  affine(1, 2) = 500 * unit(rng);
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  if (mirror) m(0, 0) = -1.0;
  return m * affine * perspective;
}

PointSet Apply(const Eigen::Matrix3d& h, const PointSet& points) {
  PointSet out;
  for (int i = 0; i < kPointsPerMarker; ++i) out[i] = (h * points[i].homogeneous()).hnormalized();
  return out;
}

TEST(OrderType, OrientationPreservingHomographiesKeepIdAndLabels) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, kPointsPerMarker - 1);
  for (int trial = 0; trial < 500; ++trial) {
    const int id = 1 + trial % kNumMarkerIds;
    PointSet points = Apply(RandomHomography(rng, false), MarkerModelPoints(id));
    // Shuffle the input order: the labels must come from geometry, not from the order given.
    Labelling permutation = {0, 1, 2, 3, 4, 5};
    std::shuffle(permutation.begin(), permutation.end(), rng);
    PointSet shuffled;
    for (int i = 0; i < kPointsPerMarker; ++i) shuffled[permutation[i]] = points[i];
    const auto identity = IdentifyMarker(shuffled);
    ASSERT_TRUE(identity.has_value());
    ASSERT_EQ(identity->id, id) << "trial " << trial;
    for (int l = 0; l < kPointsPerMarker; ++l) {
      EXPECT_EQ(identity->point_for_label[l], permutation[l]) << "trial " << trial;
    }
  }
}

// Markers 1 and 3 are chiral: a mirror image has another order type. Markers 2 and 4 are not
// (marker 2's points are symmetric about x = 127.5), so their mirror images keep the ID but get
// other labels: a print seen in a mirror never passes for the marker with its true labels.
TEST(OrderType, MirroredSetsAreNotTheMarker) {
  std::mt19937 rng(11);
  const Labelling identity_labels = {0, 1, 2, 3, 4, 5};
  for (int trial = 0; trial < 200; ++trial) {
    const int id = 1 + trial % kNumMarkerIds;
    const auto identity = IdentifyMarker(Apply(RandomHomography(rng, true), MarkerModelPoints(id)));
    ASSERT_TRUE(identity.has_value());
    EXPECT_FALSE(identity->id == id && identity->point_for_label == identity_labels)
        << "trial " << trial;
    if (id == 1 || id == 3) {
      EXPECT_NE(identity->id, id) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace otslam::markers
