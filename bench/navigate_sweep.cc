// Constant against variable advance over many seeds (issue 7's bar: the variable advance reaches
// each waypoint within 10 cm in fewer steps than the constant one, over 20 seeds, mean and
// spread). Runs `otslam run` on a navigate scenario that compares both modes, for seeds 1..N
// (each in its own folder), reads every report.json and prints per mode the runs that reached
// the goal within its expectation without a collision, the runs whose every waypoint was
// reached within 10 cm (true distance where the robot believed itself there), and the mean,
// standard deviation and range of the motions, the robot time and the final error; then on how
// many seeds the variable advance took fewer motions than the constant one. Not a test: run it
// by hand, its table goes in the README.
//
//   build/release/bench/navigate_sweep build/release/tools/otslam 20 scenarios/navigate-thesis.yaml
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

constexpr double kWaypointBarM = 0.10;  // issue 7: each waypoint within 10 cm

struct Spread {
  std::vector<double> values;
  std::string Text(const char* format) const {
    if (values.empty()) return "-";
    double mean = 0.0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    double var = 0.0;
    for (double v : values) var += (v - mean) * (v - mean);
    const double sd = values.size() > 1 ? std::sqrt(var / (values.size() - 1.0)) : 0.0;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const std::string f =
        std::string(format) + " ± " + format + " (" + format + " .. " + format + ")";
    char text[128];
    std::snprintf(text, sizeof text, f.c_str(), mean, sd, *lo, *hi);
    return text;
  }
};

// The median, 95th percentile and largest of many values (the estimate's error at every stop of
// every seed: what an arrival radius must leave room for).
std::string Quantiles(std::vector<double> values) {
  if (values.empty()) return "-";
  std::sort(values.begin(), values.end());
  const auto at = [&](double q) {
    return values[static_cast<size_t>(std::lround(q * (values.size() - 1)))];
  };
  char text[128];
  std::snprintf(text, sizeof text, "%zu: median %.1f, 95th percentile %.1f, largest %.1f",
                values.size(), at(0.5), at(0.95), values.back());
  return text;
}

struct Mode {
  int runs = 0, reached = 0, waypoints_ok = 0, collisions = 0;
  Spread motions, seconds, error_cm, worst_waypoint_cm;
  std::vector<double> stop_error_cm, arrival_error_cm, arrival_distance_cm;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s OTSLAM SEEDS NAVIGATE_SCENARIO.yaml\n", argv[0]);
    return 2;
  }
  const std::string otslam = argv[1];
  const int seeds = std::atoi(argv[2]);
  const std::filesystem::path scenario = argv[3];
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "otslam_nav_sweep";
  std::map<std::string, Mode> modes;
  std::vector<std::string> order;
  int compared = 0, variable_fewer = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const std::filesystem::path out =
        root / (scenario.stem().string() + "-" + std::to_string(seed));
    const std::string command = otslam + " -q run " + scenario.string() + " --out " + out.string() +
                                " --seed " + std::to_string(seed) + " >/dev/null";
    const int status = std::system(command.c_str());
    std::ifstream in(out / "report.json");
    if (!in) {
      std::fprintf(stderr, "seed %d: no report (status %d)\n", seed, status);
      continue;
    }
    const nlohmann::json report = nlohmann::json::parse(in);
    std::map<std::string, int> motions_of;
    for (const nlohmann::json& run : report["runs"]) {
      const std::string name = run["advance"].get<std::string>();
      if (!modes.count(name)) order.push_back(name);
      Mode& m = modes[name];
      const std::string prefix = name + ":";
      const bool failed = std::any_of(
          report["failures"].begin(), report["failures"].end(),
          [&](const nlohmann::json& f) { return f.get<std::string>().rfind(prefix, 0) == 0; });
      ++m.runs;
      m.reached += !failed;
      m.waypoints_ok += run["reached"].get<bool>() &&
                        run["worst_waypoint_error_m"].get<double>() <= kWaypointBarM;
      m.collisions += run["collisions"].get<int>();
      m.motions.values.push_back(run["motions"].get<int>());
      m.seconds.values.push_back(run["robot_seconds"].get<double>());
      m.error_cm.values.push_back(100 * run["final_error_m"].get<double>());
      m.worst_waypoint_cm.values.push_back(100 * run["worst_waypoint_error_m"].get<double>());
      for (const nlohmann::json& e : run["stop_errors_m"])
        m.stop_error_cm.push_back(100 * e.get<double>());
      for (const nlohmann::json& a : run["arrivals"]) {
        m.arrival_error_cm.push_back(100 * a["estimate_error_m"].get<double>());
        m.arrival_distance_cm.push_back(100 * a["true_distance_m"].get<double>());
      }
      if (!failed) motions_of[name] = run["motions"].get<int>();
    }
    if (motions_of.count("variable") && motions_of.count("constant")) {
      ++compared;
      variable_fewer += motions_of["variable"] < motions_of["constant"];
    }
    std::fprintf(stderr, "seed %d done\n", seed);
  }
  std::printf("%s, seeds 1..%d: mean ± standard deviation (min .. max)\n\n", scenario.c_str(),
              seeds);
  std::printf(
      "| advance | runs meeting the expectations | every waypoint within 10 cm | motions | "
      "robot time (s) | final error (cm) | worst waypoint error (cm) | collisions |\n"
      "|---|---|---|---|---|---|---|---|\n");
  for (const std::string& name : order) {
    const Mode& m = modes[name];
    std::printf("| %s | %d of %d | %d of %d | %s | %s | %s | %s | %d |\n", name.c_str(), m.reached,
                m.runs, m.waypoints_ok, m.runs, m.motions.Text("%.1f").c_str(),
                m.seconds.Text("%.1f").c_str(), m.error_cm.Text("%.1f").c_str(),
                m.worst_waypoint_cm.Text("%.1f").c_str(), m.collisions);
  }
  std::printf("\nthe estimate's error against the truth (cm):\n\n");
  for (const std::string& name : order) {
    const Mode& m = modes[name];
    std::printf("- %s: at every stop, %s\n", name.c_str(), Quantiles(m.stop_error_cm).c_str());
    std::printf("- %s: at the stops believed at a waypoint, %s\n", name.c_str(),
                Quantiles(m.arrival_error_cm).c_str());
    std::printf("- %s: the true distance to the waypoint there, %s\n", name.c_str(),
                Quantiles(m.arrival_distance_cm).c_str());
  }
  std::printf(
      "\nthe variable advance took fewer motions than the constant one on %d of %d seeds "
      "where both met the expectations\n",
      variable_fewer, compared);
  return 0;
}
