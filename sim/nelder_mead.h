// A derivative-free minimiser (Nelder and Mead's simplex, with the usual coefficients) for the
// few parameters `otslam fit-motion` tunes: the simulator's outcome is piecewise smooth in them
// (friction switches between sticking and sliding), so numeric derivatives would mislead Ceres.
#pragma once

#include <functional>
#include <vector>

namespace otslam::sim {

struct NelderMeadOptions {
  double initial_step = 0.2;  // the first simplex's edge along each axis
  int max_evaluations = 500;
  double tolerance = 1e-6;  // stop when the simplex's costs differ by less than this
};

struct NelderMeadResult {
  std::vector<double> x;
  double cost = 0.0;
  int evaluations = 0;
};

NelderMeadResult MinimizeNelderMead(const std::function<double(const std::vector<double>&)>& cost,
                                    std::vector<double> start, const NelderMeadOptions& options);

}  // namespace otslam::sim
