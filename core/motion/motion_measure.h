// One run of a timed primitive in the units of the thesis's tables (section 3.6), and the
// statistics of a row. The simulator measures runs on its true poses, the overhead rig on the
// back marker's poses on the floor; both come here to be counted the same way.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/motion/motion_tables.h"

namespace otslam::motion {

// One run's outcome in the tables' units (see MotionRow).
struct MotionMeasure {
  double deg = 0.0;
  double cm = 0.0;
};

// A heading change in degrees as the tables count it: turns and arcs go left, so they read in
// [-90, 270) (a 1 s turn passes 180 degrees); straight runs in (-180, 180].
double TurnDegrees(MotionKind kind, double yaw_change_rad);
// From the robot's poses on the floor before and after a run, and where on the robot the
// measured marker sits (B frame; zero when the poses are the marker's own).
MotionMeasure MeasureFromPoses(MotionKind kind, const geometry::Pose2& before,
                               const geometry::Pose2& after, const Eigen::Vector2d& marker_in_b);
// Mean and sample standard deviation of the runs.
MotionRow Summarize(double t_s, const std::vector<MotionMeasure>& runs);

}  // namespace otslam::motion
