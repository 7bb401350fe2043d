#include "core/markers/order_type.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace otslam::markers {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - a;
  return u.x() * v.y() - u.y() * v.x();
}

// Hull points of a set in general position: p is on the hull iff some directed line from p to
// another point has every remaining point on one side (all left).
bool OnConvexHull(const LambdaMatrix& lambda, int p) {
  for (int q = 0; q < kPointsPerMarker; ++q) {
    if (q != p && lambda[p][q] == kPointsPerMarker - 2) return true;
  }
  return false;
}

}  // namespace

LambdaMatrix ComputeLambdaMatrix(const PointSet& points) {
  LambdaMatrix lambda{};
  for (int i = 0; i < kPointsPerMarker; ++i) {
    for (int j = 0; j < kPointsPerMarker; ++j) {
      if (i == j) continue;
      int left = 0;
      for (int k = 0; k < kPointsPerMarker; ++k) {
        if (k != i && k != j && Cross(points[i], points[j], points[k]) > 0.0) ++left;
      }
      lambda[i][j] = left;
    }
  }
  return lambda;
}

OrderTypeVector UpperTriangleVector(const LambdaMatrix& lambda, const Labelling& labelling) {
  OrderTypeVector out{};
  int n = 0;
  for (int i = 0; i < kPointsPerMarker; ++i) {
    for (int j = i + 1; j < kPointsPerMarker; ++j) out[n++] = lambda[labelling[i]][labelling[j]];
  }
  return out;
}

bool InGeneralPosition(const PointSet& points) {
  double scale = 0.0;
  for (const auto& p : points) scale = std::max(scale, (p - points[0]).squaredNorm());
  if (scale == 0.0) return false;
  for (int i = 0; i < kPointsPerMarker; ++i) {
    for (int j = i + 1; j < kPointsPerMarker; ++j) {
      for (int k = j + 1; k < kPointsPerMarker; ++k) {
        if (std::abs(Cross(points[i], points[j], points[k])) <= 1e-9 * scale) return false;
      }
    }
  }
  return true;
}

std::vector<OrderTypeCandidate> CandidateOrderTypes(const PointSet& points) {
  assert(InGeneralPosition(points));
  const LambdaMatrix lambda = ComputeLambdaMatrix(points);
  std::vector<OrderTypeCandidate> out;
  for (int p = 0; p < kPointsPerMarker; ++p) {
    if (!OnConvexHull(lambda, p)) continue;
    OrderTypeCandidate candidate;
    candidate.labelling[0] = p;
    int n = 1;
    for (int q = 0; q < kPointsPerMarker; ++q) {
      if (q != p) candidate.labelling[n++] = q;
    }
    // From a hull point the others span less than a half-turn, so lambda[p][.] takes each value
    // n-2 ... 0 exactly once and sorting by it is the angular order.
    std::sort(candidate.labelling.begin() + 1, candidate.labelling.end(),
              [&](int a, int b) { return lambda[p][a] > lambda[p][b]; });
    candidate.vector = UpperTriangleVector(lambda, candidate.labelling);
    out.push_back(candidate);
  }
  return out;
}

std::optional<OrderTypeCandidate> CanonicalOrderType(const PointSet& points) {
  if (!InGeneralPosition(points)) return std::nullopt;
  const std::vector<OrderTypeCandidate> candidates = CandidateOrderTypes(points);
  return *std::min_element(candidates.begin(), candidates.end(),
                           [](const auto& a, const auto& b) { return a.vector < b.vector; });
}

const OrderTypeCandidate& MarkerOrderType(int id) {
  static const std::array<OrderTypeCandidate, kNumMarkerIds> kTypes = [] {
    std::array<OrderTypeCandidate, kNumMarkerIds> types;
    for (int i = 0; i < kNumMarkerIds; ++i)
      types[i] = *CanonicalOrderType(MarkerModelPoints(i + 1));
    return types;
  }();
  assert(id >= 1 && id <= kNumMarkerIds);
  return kTypes[id - 1];
}

std::optional<MarkerIdentity> IdentifyMarker(const PointSet& points) {
  const std::optional<OrderTypeCandidate> canonical = CanonicalOrderType(points);
  if (!canonical) return std::nullopt;
  MarkerIdentity identity;
  identity.vector = canonical->vector;
  identity.id = kUnknownMarkerId;
  identity.point_for_label = canonical->labelling;
  for (int id = 1; id <= kNumMarkerIds; ++id) {
    const OrderTypeCandidate& model = MarkerOrderType(id);
    if (model.vector != canonical->vector) continue;
    identity.id = id;
    // Canonical position k holds image point canonical->labelling[k] and model label
    // model.labelling[k].
    for (int k = 0; k < kPointsPerMarker; ++k) {
      identity.point_for_label[model.labelling[k]] = canonical->labelling[k];
    }
    break;
  }
  return identity;
}

}  // namespace otslam::markers
