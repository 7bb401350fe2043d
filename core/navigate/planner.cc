#include "core/navigate/planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <queue>

namespace otslam::navigate {

bool PlanOptions::IsValid(std::string* error) const {
  if (!(preferred_clearance_m > 0.0) || !(clearance_weight >= 0.0) || !(max_leg_m > 0.0)) {
    *error = "plan: preferred_clearance_m and max_leg_m positive, clearance_weight not negative";
    return false;
  }
  return true;
}

namespace {

std::string Cm(const Eigen::Vector2d& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.0f, %.0f) cm", 100 * p.x(), 100 * p.y());
  return text;
}

// The safe cell nearest to `from` (breadth first over all cells); (-1, -1) when none.
Eigen::Vector2i NearestSafe(const OccupancyGrid& grid, const Eigen::Vector2i& from) {
  std::vector<std::uint8_t> seen(static_cast<size_t>(grid.width()) * grid.height(), 0);
  std::deque<Eigen::Vector2i> queue{from};
  seen[static_cast<size_t>(from.y()) * grid.width() + from.x()] = 1;
  while (!queue.empty()) {
    const Eigen::Vector2i c = queue.front();
    queue.pop_front();
    if (grid.Safe(c.x(), c.y())) return c;
    for (const Eigen::Vector2i& d : {Eigen::Vector2i(1, 0), Eigen::Vector2i(-1, 0),
                                     Eigen::Vector2i(0, 1), Eigen::Vector2i(0, -1)}) {
      const Eigen::Vector2i n = c + d;
      if (!grid.Contains(n.x(), n.y())) continue;
      std::uint8_t& s = seen[static_cast<size_t>(n.y()) * grid.width() + n.x()];
      if (s) continue;
      s = 1;
      queue.push_back(n);
    }
  }
  return {-1, -1};
}

// A* over safe cells; the cells from start to goal, empty when the goal cannot be reached.
std::vector<Eigen::Vector2i> AStar(const OccupancyGrid& grid, const Eigen::Vector2i& start,
                                   const Eigen::Vector2i& goal, const PlanOptions& options) {
  const int w = grid.width();
  const size_t n = static_cast<size_t>(w) * grid.height();
  const auto index = [w](const Eigen::Vector2i& c) {
    return static_cast<size_t>(c.y()) * w + c.x();
  };
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  const auto heuristic = [&](const Eigen::Vector2i& c) { return (goal - c).cast<double>().norm(); };
  using Entry = std::pair<double, int>;  // f, index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[index(start)] = 0.0;
  open.push({heuristic(start), static_cast<int>(index(start))});
  while (!open.empty()) {
    const int at = open.top().second;
    open.pop();
    if (closed[at]) continue;
    closed[at] = 1;
    const Eigen::Vector2i c(at % w, at / w);
    if (c == goal) break;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Eigen::Vector2i next = c + Eigen::Vector2i(dx, dy);
        if (!grid.Safe(next.x(), next.y())) continue;
        // No corner cutting: a diagonal step needs both of its side cells safe.
        if (dx != 0 && dy != 0 && (!grid.Safe(c.x() + dx, c.y()) || !grid.Safe(c.x(), c.y() + dy)))
          continue;
        const double clearance = grid.Clearance(next.x(), next.y());
        const double shortfall = std::max(0.0, options.preferred_clearance_m - clearance) /
                                 options.preferred_clearance_m;
        const double step =
            (dx != 0 && dy != 0 ? M_SQRT2 : 1.0) * (1.0 + options.clearance_weight * shortfall);
        const size_t k = index(next);
        if (cost[at] + step < cost[k]) {
          cost[k] = cost[at] + step;
          parent[k] = at;
          open.push({cost[k] + heuristic(next), static_cast<int>(k)});
        }
      }
    }
  }
  if (!closed[index(goal)]) return {};
  std::vector<Eigen::Vector2i> cells;
  for (int k = static_cast<int>(index(goal)); k != -1; k = parent[k])
    cells.emplace_back(k % w, k / w);
  std::reverse(cells.begin(), cells.end());
  return cells;
}

}  // namespace

Plan PlanPath(const OccupancyGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
              const PlanOptions& options) {
  Plan plan;
  const Eigen::Vector2i goal_cell = grid.CellOf(goal);
  if (!grid.Safe(goal_cell.x(), goal_cell.y())) {
    plan.why = "the goal " + Cm(goal) + " is closer than " +
               std::to_string(static_cast<int>(std::lround(100 * grid.required_clearance_m()))) +
               " cm to an obstacle, or outside the map";
    return plan;
  }
  Eigen::Vector2i start_cell = grid.CellOf(start);
  if (!grid.Contains(start_cell.x(), start_cell.y())) {
    plan.why = "the start " + Cm(start) + " is outside the map";
    return plan;
  }
  std::vector<Eigen::Vector2d> head{start};
  if (!grid.Safe(start_cell.x(), start_cell.y())) {
    start_cell = NearestSafe(grid, start_cell);
    if (start_cell.x() < 0) {
      plan.why = "no safe cell anywhere in the map";
      return plan;
    }
    head.push_back(grid.CentreOf(start_cell.x(), start_cell.y()));
  }
  const std::vector<Eigen::Vector2i> cells = AStar(grid, start_cell, goal_cell, options);
  if (cells.empty()) {
    plan.why = "no safe path from " + Cm(start) + " to " + Cm(goal);
    return plan;
  }
  plan.found = true;
  plan.path = head;
  for (size_t k = 1; k + 1 < cells.size(); ++k)
    plan.path.push_back(grid.CentreOf(cells[k].x(), cells[k].y()));
  plan.path.push_back(goal);

  // String pulling from the first safe point (the escape to it, if any, is a waypoint itself).
  size_t from = head.size() - 1;
  if (head.size() > 1) plan.waypoints.push_back(head.back());
  while (from + 1 < plan.path.size()) {
    size_t to = from + 1;
    for (size_t k = plan.path.size() - 1; k > from + 1; --k) {
      if ((plan.path[k] - plan.path[from]).norm() <= options.max_leg_m &&
          grid.SegmentSafe(plan.path[from], plan.path[k])) {
        to = k;
        break;
      }
    }
    plan.waypoints.push_back(plan.path[to]);
    from = to;
  }
  Eigen::Vector2d previous = start;
  for (const Eigen::Vector2d& w : plan.waypoints) {
    plan.length_m += (w - previous).norm();
    previous = w;
  }
  return plan;
}

}  // namespace otslam::navigate
