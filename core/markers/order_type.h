// Order types identify the markers (thesis section 2.2, after de la Fraga and Cruz-Hernandez
// 2019): for six points in general position, which points lie left of which directed lines is
// invariant under every orientation-preserving projective map, so the same numbers come out of
// the printed model and of any photo of it. The lambda matrix counts, for each ordered pair
// (i, j), the points strictly left of the line p_i -> p_j; its upper triangle, read row by row
// under a canonical labelling, is a 15-value vector whose lexicographic minimum over the
// convex-hull starting points names the marker and tells which photo point is which model point.
//
// "Left" is cross((p_j - p_i), (p_k - p_i)) > 0 computed on the raw coordinates. The model
// (Table 2.1) and image pixels both have y pointing down, so they share a handedness and the
// same rule applies to both without flipping (flipping one of them would mirror the labels).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "core/markers/marker_model.h"

namespace otslam::markers {

constexpr int kOrderTypeLength = kPointsPerMarker * (kPointsPerMarker - 1) / 2;  // 15

using PointSet = std::array<Eigen::Vector2d, kPointsPerMarker>;
using LambdaMatrix = std::array<std::array<int, kPointsPerMarker>, kPointsPerMarker>;
using OrderTypeVector = std::array<int, kOrderTypeLength>;
using Labelling = std::array<int, kPointsPerMarker>;  // labelling[k]: input index of point k

// lambda[i][j] = number of points strictly left of p_i -> p_j; the diagonal is 0.
LambdaMatrix ComputeLambdaMatrix(const PointSet& points);

// The upper triangle of `lambda` under `labelling`, row by row (15 values).
OrderTypeVector UpperTriangleVector(const LambdaMatrix& lambda, const Labelling& labelling);

// True if no three points are collinear (within a relative tolerance on the cross product).
bool InGeneralPosition(const PointSet& points);

// One candidate per convex-hull point, in the order of the input indices of the hull points:
// the hull point first, then the others sorted so that the first row of the vector decreases
// (n-2, ..., 0). Precondition: InGeneralPosition(points).
struct OrderTypeCandidate {
  Labelling labelling{};
  OrderTypeVector vector{};
};
std::vector<OrderTypeCandidate> CandidateOrderTypes(const PointSet& points);

// The lexicographically smallest candidate: the set's order type and canonical labelling.
// Nullopt if the points are not in general position.
std::optional<OrderTypeCandidate> CanonicalOrderType(const PointSet& points);

// A 6-point set recognised as a marker. For ID 1..4, point_for_label[l] is the input index of
// model point l (Table 2.1 order). For kUnknownMarkerId the labels follow the canonical order.
struct MarkerIdentity {
  int id = 0;
  Labelling point_for_label{};
  OrderTypeVector vector{};
};
// Nullopt if the points are not in general position; id kUnknownMarkerId for a set whose order
// type is none of the four markers'.
std::optional<MarkerIdentity> IdentifyMarker(const PointSet& points);

// The order type of marker `id`'s model points. Precondition: 1 <= id <= kNumMarkerIds.
const OrderTypeCandidate& MarkerOrderType(int id);

}  // namespace otslam::markers
