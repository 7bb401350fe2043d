// The mission's quality bars and speed over many seeds: runs `otslam run` on each scenario for
// seeds 1..N (each run in its own folder), reads every report.json and prints, per scenario, how
// many runs met the bars (completed, no collision, joint marker RMS <= 2 cm, largest
// <= 5 cm, extent within 2 %) and the median wall times of the whole run and of each
// optimisation. Not a test: run it by hand, its table goes in the README.
//
//   build/release/bench/mission_sweep build/release/tools/otslam 20
//       scenarios/thesis-test1.yaml scenarios/thesis-test2.yaml   (one line)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double Max(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}

double ExtentError(const nlohmann::json& method) {
  double worst = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    const double truth = method["extent_true_m"][axis].get<double>();
    worst = std::max(worst, std::abs(method["extent_m"][axis].get<double>() / truth - 1.0));
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s OTSLAM SEEDS SCENARIO.yaml...\n", argv[0]);
    return 2;
  }
  const std::string otslam = argv[1];
  const int seeds = std::atoi(argv[2]);
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "otslam_sweep";
  std::printf(
      "| scenario | runs meeting the bars | completed | no collision | joint RMS max (cm) "
      "| joint largest max (cm) | extent error max (%%) | run (s, median) | thesis opt (ms) "
      "| joint opt (ms) |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (int s = 3; s < argc; ++s) {
    const std::filesystem::path scenario = argv[s];
    int ok = 0, completed = 0, clean = 0;
    std::vector<double> rms, largest, extent, wall, thesis_s, joint_s;
    for (int seed = 1; seed <= seeds; ++seed) {
      const std::filesystem::path out =
          root / (scenario.stem().string() + "-" + std::to_string(seed));
      const std::string command = otslam + " -q run " + scenario.string() +
                                  " --no-progress --out " + out.string() + " --seed " +
                                  std::to_string(seed) + " >/dev/null";
      const int status = std::system(command.c_str());
      std::ifstream in(out / "report.json");
      if (!in) {
        std::fprintf(stderr, "%s seed %d: no report (status %d)\n", scenario.c_str(), seed, status);
        continue;
      }
      const nlohmann::json r = nlohmann::json::parse(in);
      const nlohmann::json& joint = r["joint"];
      const bool has_truth = !joint["marker_error_rms_m"].is_null();
      completed += r["completed"].get<bool>();
      clean += r["collisions"].get<int>() == 0;
      wall.push_back(r["wall_seconds"].get<double>());
      thesis_s.push_back(r["thesis"]["seconds"].get<double>() * 1e3);
      joint_s.push_back(joint["seconds"].get<double>() * 1e3);
      bool bars = r["completed"].get<bool>() && r["collisions"].get<int>() == 0 && has_truth;
      if (has_truth) {
        rms.push_back(joint["marker_error_rms_m"].get<double>() * 100);
        largest.push_back(joint["marker_error_max_m"].get<double>() * 100);
        extent.push_back(ExtentError(joint) * 100);
        bars = bars && rms.back() <= 2.0 && largest.back() <= 5.0 && extent.back() <= 2.0;
      }
      ok += bars;
      if (!bars) {
        std::fprintf(stderr, "%s seed %d: bars not met (%s)\n", scenario.c_str(), seed,
                     r["end_reason"].get<std::string>().c_str());
      }
    }
    std::printf("| %s | %d / %d | %d | %d | %.2f | %.2f | %.2f | %.3f | %.2f | %.2f |\n",
                scenario.stem().c_str(), ok, seeds, completed, clean, Max(rms), Max(largest),
                Max(extent), Median(wall), Median(thesis_s), Median(joint_s));
  }
  return 0;
}
