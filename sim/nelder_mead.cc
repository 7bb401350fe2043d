#include "sim/nelder_mead.h"

#include <algorithm>
#include <numeric>

namespace otslam::sim {

NelderMeadResult MinimizeNelderMead(const std::function<double(const std::vector<double>&)>& cost,
                                    std::vector<double> start, const NelderMeadOptions& options) {
  const size_t n = start.size();
  std::vector<std::vector<double>> simplex(n + 1, start);
  for (size_t i = 0; i < n; ++i) simplex[i + 1][i] += options.initial_step;
  std::vector<double> costs(n + 1);
  int evaluations = 0;
  auto evaluate = [&](const std::vector<double>& x) {
    ++evaluations;
    return cost(x);
  };
  for (size_t i = 0; i <= n; ++i) costs[i] = evaluate(simplex[i]);

  std::vector<size_t> order(n + 1);
  auto along = [&](const std::vector<double>& centroid, const std::vector<double>& worst,
                   double t) {
    std::vector<double> x(n);
    for (size_t k = 0; k < n; ++k) x[k] = centroid[k] + t * (worst[k] - centroid[k]);
    return x;
  };
  while (evaluations < options.max_evaluations) {
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return costs[a] < costs[b]; });
    const size_t best = order.front(), worst = order.back(), second = order[n - 1];
    if (costs[worst] - costs[best] < options.tolerance) break;
    std::vector<double> centroid(n, 0.0);
    for (size_t i : order) {
      if (i == worst) continue;
      for (size_t k = 0; k < n; ++k) centroid[k] += simplex[i][k] / n;
    }
    const std::vector<double> reflected = along(centroid, simplex[worst], -1.0);
    const double reflected_cost = evaluate(reflected);
    if (reflected_cost < costs[best]) {
      const std::vector<double> expanded = along(centroid, simplex[worst], -2.0);
      const double expanded_cost = evaluate(expanded);
      const bool take_expanded = expanded_cost < reflected_cost;
      simplex[worst] = take_expanded ? expanded : reflected;
      costs[worst] = take_expanded ? expanded_cost : reflected_cost;
      continue;
    }
    if (reflected_cost < costs[second]) {
      simplex[worst] = reflected;
      costs[worst] = reflected_cost;
      continue;
    }
    const bool outside = reflected_cost < costs[worst];
    const std::vector<double> contracted =
        along(centroid, outside ? reflected : simplex[worst], 0.5);
    const double contracted_cost = evaluate(contracted);
    if (contracted_cost < std::min(reflected_cost, costs[worst])) {
      simplex[worst] = contracted;
      costs[worst] = contracted_cost;
      continue;
    }
    for (size_t i = 0; i <= n; ++i) {  // shrink toward the best
      if (i == best) continue;
      for (size_t k = 0; k < n; ++k)
        simplex[i][k] = simplex[best][k] + 0.5 * (simplex[i][k] - simplex[best][k]);
      costs[i] = evaluate(simplex[i]);
    }
  }
  const size_t best = std::min_element(costs.begin(), costs.end()) - costs.begin();
  return {simplex[best], costs[best], evaluations};
}

}  // namespace otslam::sim
