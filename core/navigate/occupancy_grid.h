// The floor as a grid of cells for planning: a cell is occupied where a wall or a box is, and
// unsafe where the robot's centre would bring its body (a disc of the robot's radius, since it
// turns in place) within the safety margin of an occupied cell. The distance of every cell to
// the nearest obstacle is kept too, so the planner can prefer paths away from walls.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/navigate/layout.h"

namespace otslam::navigate {

struct GridOptions {
  double cell_m = 0.02;
  // The robot turns in place, so it needs a disc: half the diagonal of the K0073's 0.23 x
  // 0.15 m chassis (robots/k0073.yaml) is 0.137 m.
  double robot_radius_m = 0.14;
  double safety_margin_m = 0.03;  // kept free beyond the radius (the map's and motion's errors)
  double border_m = 0.10;         // the grid reaches this far beyond the layout
  bool IsValid(std::string* error) const;
};

class OccupancyGrid {
 public:
  // Precondition: options.IsValid(), the layout is not empty.
  OccupancyGrid(const Layout& layout, const GridOptions& options);

  int width() const { return width_; }
  int height() const { return height_; }
  const GridOptions& options() const { return options_; }
  Eigen::Vector2d origin() const { return origin_; }  // the corner of cell (0, 0)

  bool Contains(int i, int j) const { return i >= 0 && j >= 0 && i < width_ && j < height_; }
  Eigen::Vector2i CellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d CentreOf(int i, int j) const;

  bool Occupied(int i, int j) const { return occupied_[Index(i, j)] != 0; }
  // Metres from the cell's centre to the nearest occupied cell's centre (0 when occupied;
  // outside the grid counts as occupied).
  double Clearance(int i, int j) const { return clearance_m_[Index(i, j)]; }
  double ClearanceAt(const Eigen::Vector2d& p) const;
  // The robot may stand with its centre here: clearance of at least radius + margin.
  bool Safe(int i, int j) const { return Contains(i, j) && Clearance(i, j) >= required_m_; }
  bool SafeAt(const Eigen::Vector2d& p) const;
  // Every cell the straight segment passes through is safe.
  bool SegmentSafe(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  double required_clearance_m() const { return required_m_; }

 private:
  size_t Index(int i, int j) const { return static_cast<size_t>(j) * width_ + i; }

  GridOptions options_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0, height_ = 0;
  double required_m_ = 0.0;
  std::vector<std::uint8_t> occupied_;
  std::vector<float> clearance_m_;
};

}  // namespace otslam::navigate
