// The mission's quality bars and speed over many seeds: runs `otslam run` on each scenario for
// seeds 1..N (each run in its own folder), reads every report.json and prints, per scenario, how
// many runs met the bars (completed, no collision, joint marker RMS <= 2 cm, largest
// <= 5 cm, extent within 2 %, final reprojection RMS below 1 px for both methods), how many met
// every expectation of their scenario file, the markers mapped, and the median wall times of the
// whole run and of each optimisation; then Table 4.1's rows for both optimisations summarised
// over the seeds. Not a test: run it by hand, its tables go in the README.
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

double Min(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::min_element(v.begin(), v.end());
}

double Mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? NAN : sum / v.size();
}

// A report field over the runs (null fields, such as truth on hardware, left out), times `scale`.
std::vector<double> Field(const std::vector<nlohmann::json>& reports, const char* method,
                          const char* key, double scale = 1.0) {
  std::vector<double> out;
  for (const nlohmann::json& r : reports) {
    const nlohmann::json& v = method ? r[method][key] : r[key];
    if (v.is_number()) out.push_back(v.get<double>() * scale);
  }
  return out;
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
  std::vector<std::pair<std::string, std::vector<nlohmann::json>>> runs;
  for (int s = 3; s < argc; ++s) {
    const std::filesystem::path scenario = argv[s];
    std::vector<nlohmann::json> reports;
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
      reports.push_back(nlohmann::json::parse(in));
    }
    runs.emplace_back(scenario.stem().string(), std::move(reports));
  }

  std::printf(
      "| scenario | runs meeting the bars | every expectation | completed | no collision "
      "| markers mapped (mean, least) | joint RMS max (cm) | joint largest max (cm) "
      "| extent error max (%%) | final RMS max, thesis / joint (px) | run (s, median) "
      "| thesis opt (ms) | joint opt (ms) "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [name, reports] : runs) {
    int ok = 0, expected = 0, completed = 0, clean = 0;
    std::vector<double> rms, largest, extent;
    for (const nlohmann::json& r : reports) {
      const nlohmann::json& joint = r["joint"];
      const bool has_truth = !joint["marker_error_rms_m"].is_null();
      completed += r["completed"].get<bool>();
      clean += r["collisions"].get<int>() == 0;
      expected += r["expectations_met"].get<bool>();
      bool bars = r["completed"].get<bool>() && r["collisions"].get<int>() == 0 && has_truth &&
                  r["thesis"]["rms_final_px"].get<double>() < 1.0 &&
                  joint["rms_final_px"].get<double>() < 1.0;
      if (has_truth) {
        rms.push_back(joint["marker_error_rms_m"].get<double>() * 100);
        largest.push_back(joint["marker_error_max_m"].get<double>() * 100);
        extent.push_back(ExtentError(joint) * 100);
        bars = bars && rms.back() <= 2.0 && largest.back() <= 5.0 && extent.back() <= 2.0;
      }
      ok += bars;
      if (!bars) {
        std::fprintf(stderr, "%s seed %d: bars not met (%s)\n", name.c_str(), r["seed"].get<int>(),
                     r["end_reason"].get<std::string>().c_str());
      }
    }
    const std::vector<double> markers = Field(reports, nullptr, "markers_mapped");
    std::printf(
        "| %s | %d / %zu | %d | %d | %d | %.1f, %.0f | %.2f | %.2f | %.2f | %.2f / %.2f | %.3f "
        "| %.2f | %.2f |\n",
        name.c_str(), ok, reports.size(), expected, completed, clean, Mean(markers), Min(markers),
        Max(rms), Max(largest), Max(extent), Max(Field(reports, "thesis", "rms_final_px")),
        Max(Field(reports, "joint", "rms_final_px")),
        Median(Field(reports, nullptr, "wall_seconds")),
        Median(Field(reports, "thesis", "seconds", 1e3)),
        Median(Field(reports, "joint", "seconds", 1e3)));
  }

  // Table 4.1's rows (the thesis: 10 markers, 26-32 images, RMS 72-80 px -> 0.5-0.7 px, largest
  // uncertainty 9.7 cm, map 184-196 x 120 cm), medians over the seeds unless said otherwise.
  std::printf(
      "\n| scenario | method | markers | images | iterations | RMS before (px) | RMS after (px) "
      "| largest sigma x / z (cm) | extent x, y (cm, mean) | marker error RMS, median / max (cm) "
      "| ATE (cm) |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [name, reports] : runs) {
    for (const char* method : {"thesis", "joint"}) {
      const std::vector<double> error = Field(reports, method, "marker_error_rms_m", 100);
      std::vector<double> extent_x, extent_y;
      for (const nlohmann::json& r : reports) {
        if (!r[method]["extent_m"].is_array()) continue;  // a run that stopped before a map
        extent_x.push_back(r[method]["extent_m"][0].get<double>() * 100);
        extent_y.push_back(r[method]["extent_m"][1].get<double>() * 100);
      }
      std::printf(
          "| %s | %s | %.0f | %.0f | %.0f | %.1f | %.2f | %.1f / %.1f | %.1f x %.1f | %.2f / "
          "%.2f | %.1f |\n",
          name.c_str(), method, Median(Field(reports, method, "markers")),
          Median(Field(reports, method, "images")), Median(Field(reports, method, "iterations")),
          Median(Field(reports, method, "rms_initial_px")),
          Median(Field(reports, method, "rms_final_px")),
          Median(Field(reports, method, "max_sigma_thesis_x_m", 100)),
          Median(Field(reports, method, "max_sigma_thesis_z_m", 100)), Mean(extent_x),
          Mean(extent_y), Median(error), Max(error), Median(Field(reports, method, "ate_m", 100)));
    }
  }
  return 0;
}
