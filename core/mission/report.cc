#include "core/mission/report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace otslam::mission {
namespace {

// Thesis Table 4.1 and section 4.2 (real runs, arena with two objects), for the side-by-side.
struct ThesisFigures {
  const char* name;
  int markers, images, iterations;
  double rms_initial_px, rms_final_px, sigma_x_cm, sigma_z_cm, extent_x_cm, extent_z_cm;
};
constexpr ThesisFigures kThesisTest1{"test 1", 10,     42,     2785, 35.430919,
                                     0.877721, 9.7271, 5.4692, 184,  120};
constexpr ThesisFigures kThesisTest2{"test 2", 12,     44,     4517, 31.100716,
                                     0.851547, 2.4207, 5.9410, 196,  120};

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string Cm(double metres) { return Format("%.1f", metres * 100.0); }

nlohmann::json TruthJson(const std::optional<Evaluation>& truth) {
  nlohmann::json j;
  if (truth) {
    const Evaluation& e = *truth;
    j["marker_error_rms_m"] = e.marker_error_rms_m;
    j["marker_error_max_m"] = e.marker_error_max_m;
    j["markers_matched"] = e.markers_matched;
    j["markers_spurious"] = e.markers_spurious;
    j["markers_duplicated"] = e.markers_duplicated;
    j["extent_m"] = {e.extent_m.x(), e.extent_m.y()};
    j["extent_true_m"] = {e.extent_true_m.x(), e.extent_true_m.y()};
    j["ate_m"] = e.ate_m;
    j["turn_about_origin_deg"] = e.turn_about_origin_rad * 180.0 / M_PI;
    nlohmann::json markers = nlohmann::json::array();
    for (const MarkerError& m : e.marker_errors) {
      nlohmann::json marker;
      marker["key"] = m.key;
      marker["id"] = m.id;
      marker["true_xy_m"] = {m.true_xy_m.x(), m.true_xy_m.y()};
      marker["error_xy_m"] = {m.error_xy_m.x(), m.error_xy_m.y()};
      markers.push_back(marker);
    }
    j["marker_errors"] = markers;
  } else {
    for (const char* key : {"marker_error_rms_m", "marker_error_max_m", "extent_m", "extent_true_m",
                            "ate_m", "turn_about_origin_deg"}) {
      j[key] = nullptr;
    }
  }
  return j;
}

nlohmann::json FiguresJson(const OptimisationFigures& f) {
  nlohmann::json j = TruthJson(f.truth);
  j["ran"] = f.ran;
  j["markers"] = f.markers;
  j["images"] = f.images;
  j["observations"] = f.observations;
  j["outliers"] = f.outliers;
  j["merged"] = f.merged;
  j["iterations"] = f.iterations;
  j["rms_initial_px"] = f.rms_initial_px;
  j["rms_final_px"] = f.rms_final_px;
  j["rms_final_map_px"] = f.rms_final_map_px;
  j["max_sigma_thesis_x_m"] = f.max_sigma_thesis_x_m;
  j["max_sigma_thesis_z_m"] = f.max_sigma_thesis_z_m;
  j["seconds"] = f.seconds;
  j["termination"] = f.termination;
  return j;
}

double ExtentError(const Evaluation& e) {
  double worst = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    if (e.extent_true_m[axis] > 0.0) {
      worst = std::max(worst, std::abs(e.extent_m[axis] / e.extent_true_m[axis] - 1.0));
    }
  }
  return worst;
}

}  // namespace

void CheckExpectations(const Expectations& expect, bool have_truth, RunReport& report) {
  std::vector<std::string>& failures = report.failures;
  failures.clear();
  if (expect.completed && !report.completed) {
    failures.push_back("the mission did not complete (" + report.end_reason + ")");
  }
  if (expect.stops_because && report.completed) {
    failures.push_back("the mission completed; expected it to stop because of '" +
                       *expect.stops_because + "'");
  } else if (expect.stops_because &&
             report.end_reason.find(*expect.stops_because) == std::string::npos) {
    failures.push_back("the mission stopped (" + report.end_reason + "), not because of '" +
                       *expect.stops_because + "'");
  }
  if (expect.no_collision && have_truth && report.collisions > 0) {
    failures.push_back(std::to_string(report.collisions) + " collisions");
  }
  if (report.markers_mapped < expect.min_markers) {
    failures.push_back(std::to_string(report.markers_mapped) +
                       " markers mapped, expected at least " + std::to_string(expect.min_markers));
  }
  const bool judges_truth =
      expect.max_marker_error_m || expect.max_marker_rms_m || expect.max_extent_error;
  if (!judges_truth) return;
  if (!have_truth || !report.joint.ran || !report.joint.truth) {
    failures.push_back("no joint optimisation against ground truth to judge the map by");
    return;
  }
  const Evaluation& e = *report.joint.truth;
  // The error figures cover matched markers only: a marker placed far from every true one of its
  // ID (a mis-association) makes the map wrong however small they are.
  if (e.markers_spurious > 0) {
    failures.push_back(std::to_string(e.markers_spurious) +
                       " map markers lie far from every true marker of their ID");
  }
  if (e.markers_duplicated > 0) {
    failures.push_back("markers mapped twice (two map markers nearest one true marker): " +
                       std::to_string(e.markers_duplicated));
  }
  if (expect.max_marker_error_m && e.marker_error_max_m > *expect.max_marker_error_m) {
    failures.push_back("largest marker error " + Cm(e.marker_error_max_m) + " cm > " +
                       Cm(*expect.max_marker_error_m) + " cm");
  }
  if (expect.max_marker_rms_m && e.marker_error_rms_m > *expect.max_marker_rms_m) {
    failures.push_back("marker error RMS " + Cm(e.marker_error_rms_m) + " cm > " +
                       Cm(*expect.max_marker_rms_m) + " cm");
  }
  if (expect.max_extent_error && ExtentError(e) > *expect.max_extent_error) {
    failures.push_back("map extent off by " + Format("%.1f", ExtentError(e) * 100.0) + " % > " +
                       Format("%.1f", *expect.max_extent_error * 100.0) + " %");
  }
}

nlohmann::json ReportJson(const RunReport& r) {
  nlohmann::json j;
  j["version"] = 1;
  j["scenario"] = r.scenario;
  j["backend"] = r.backend;
  j["seed"] = r.seed ? nlohmann::json(*r.seed) : nlohmann::json(nullptr);
  j["resumed"] = r.resumed;
  j["markers_mapped"] = r.markers_mapped;
  j["markers_true"] = r.markers_true;
  j["images"] = r.images;
  j["collisions"] = r.collisions;
  j["completed"] = r.completed;
  j["end_reason"] = r.end_reason;
  j["robot_seconds"] = r.robot_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["mapped"] = TruthJson(r.mapped_truth);
  j["thesis"] = FiguresJson(r.thesis);
  j["joint"] = FiguresJson(r.joint);
  j["expectations_met"] = r.failures.empty();
  j["failures"] = r.failures;
  j["files"] = r.files;
  return j;
}

std::string ReportMarkdown(const RunReport& r) {
  std::ostringstream md;
  md << "# Run report: " << r.scenario << "\n\n";
  md << "Backend `" << r.backend << "`, "
     << (r.seed ? "seed " + std::to_string(*r.seed) : std::string("the scenario's seed"))
     << (r.resumed ? ", resumed" : "") << ". " << (r.completed ? "Completed" : "Not completed")
     << ": " << r.end_reason << ". " << r.images << " photos in " << Format("%.1f", r.robot_seconds)
     << " s of robot time (" << Format("%.2f", r.wall_seconds) << " s wall time).\n\n";
  md << "**Expectations: " << (r.failures.empty() ? "met" : "NOT met") << "**";
  for (const std::string& f : r.failures) md << "\n- " << f;
  md << "\n\n## Table 4.1, this run beside the thesis\n\n";
  md << "| | thesis method | joint BA | thesis test 1 | thesis test 2 |\n|---|---|---|---|---|\n";
  const auto row = [&](const std::string& name, const std::string& a, const std::string& b,
                       const std::string& t1, const std::string& t2) {
    md << "| " << name << " | " << a << " | " << b << " | " << t1 << " | " << t2 << " |\n";
  };
  const OptimisationFigures& th = r.thesis;
  const OptimisationFigures& jo = r.joint;
  const auto figure = [](const OptimisationFigures& f, const std::string& text) {
    return f.ran ? text : std::string("not run");
  };
  const auto both = [&](const std::string& name, auto get, const std::string& t1,
                        const std::string& t2) {
    row(name, figure(th, get(th)), figure(jo, get(jo)), t1, t2);
  };
  const auto integer = [](int OptimisationFigures::*field) {
    return [field](const OptimisationFigures& f) { return std::to_string(f.*field); };
  };
  const auto real = [](double OptimisationFigures::*field, const char* format, double scale) {
    return [=](const OptimisationFigures& f) { return Format(format, f.*field * scale); };
  };
  row("markers detected", std::to_string(r.markers_mapped), std::to_string(r.markers_mapped),
      std::to_string(kThesisTest1.markers), std::to_string(kThesisTest2.markers));
  row("images", std::to_string(r.images), std::to_string(r.images),
      std::to_string(kThesisTest1.images), std::to_string(kThesisTest2.images));
  both(
      "markers placed / views used / left out / merged",
      [](const OptimisationFigures& f) {
        return std::to_string(f.markers) + " / " + std::to_string(f.observations) + " / " +
               std::to_string(f.outliers) + " / " + std::to_string(f.merged);
      },
      "-", "-");
  both("iterations", integer(&OptimisationFigures::iterations),
       std::to_string(kThesisTest1.iterations), std::to_string(kThesisTest2.iterations));
  both("initial RMS (px)", real(&OptimisationFigures::rms_initial_px, "%.3f", 1.0),
       Format("%.3f", kThesisTest1.rms_initial_px), Format("%.3f", kThesisTest2.rms_initial_px));
  both("final RMS (px)", real(&OptimisationFigures::rms_final_px, "%.3f", 1.0),
       Format("%.3f", kThesisTest1.rms_final_px), Format("%.3f", kThesisTest2.rms_final_px));
  both("final RMS, map through robot poses (px)",
       real(&OptimisationFigures::rms_final_map_px, "%.3f", 1.0), "-", "-");
  both("max uncertainty X (cm)", real(&OptimisationFigures::max_sigma_thesis_x_m, "%.2f", 100.0),
       Format("%.2f", kThesisTest1.sigma_x_cm), Format("%.2f", kThesisTest2.sigma_x_cm));
  both("max uncertainty Z (cm)", real(&OptimisationFigures::max_sigma_thesis_z_m, "%.2f", 100.0),
       Format("%.2f", kThesisTest1.sigma_z_cm), Format("%.2f", kThesisTest2.sigma_z_cm));
  const auto extent = [&](const OptimisationFigures& f) {
    if (!f.ran || !f.truth) return std::string("-");
    return Cm(f.truth->extent_m.x()) + " x " + Cm(f.truth->extent_m.y());
  };
  row("map extent (cm)", extent(th), extent(jo), "184 x 120", "196 x 120");
  both("time (ms)", real(&OptimisationFigures::seconds, "%.1f", 1e3), "-", "-");
  md << "\nThesis figures: Table 4.1 and section 4.2 (real runs). Uncertainties are one sigma\n"
        "along the thesis's map axes: X along the origin's wall, Z away from it. The thesis\n"
        "method's final RMS is that of its refined views (what the thesis reports); the row\n"
        "below it is its recomposed map seen through the unchanged robot poses.\n";
  if (r.mapped_truth || th.truth || jo.truth) {
    md << "\n## Against ground truth (simulator only)\n\n";
    md << "Map frame to world frame through the origin marker's true pose, no fitting. The\n"
          "expectations judge the joint BA column.\n\n";
    md << "| | as mapped | thesis method | joint BA |\n|---|---|---|---|\n";
    const std::optional<Evaluation>& any = jo.truth ? jo.truth : r.mapped_truth;
    const auto truth_row = [&](const std::string& name, auto get) {
      md << "| " << name;
      for (const std::optional<Evaluation>* e : {&r.mapped_truth, &th.truth, &jo.truth}) {
        md << " | " << (*e ? get(**e) : std::string("-"));
      }
      md << " |\n";
    };
    truth_row("markers matched / spurious / mapped twice", [](const Evaluation& e) {
      return std::to_string(e.markers_matched) + " / " + std::to_string(e.markers_spurious) +
             " / " + std::to_string(e.markers_duplicated);
    });
    truth_row("marker error RMS (cm)",
              [](const Evaluation& e) { return Cm(e.marker_error_rms_m); });
    truth_row("marker error max (cm)",
              [](const Evaluation& e) { return Cm(e.marker_error_max_m); });
    truth_row("extent (cm), true " +
                  (any ? Cm(any->extent_true_m.x()) + " x " + Cm(any->extent_true_m.y())
                       : std::string("?")),
              [](const Evaluation& e) { return Cm(e.extent_m.x()) + " x " + Cm(e.extent_m.y()); });
    truth_row("trajectory error ATE (cm)", [](const Evaluation& e) { return Cm(e.ate_m); });
    truth_row("map turned about the origin (deg)", [](const Evaluation& e) {
      return Format("%.2f", e.turn_about_origin_rad * 180.0 / M_PI);
    });
    md << "\nMarkers in the world: " << r.markers_true << ". Collisions: " << r.collisions << ".\n";
    if (jo.truth && !jo.truth->marker_errors.empty()) {
      md << "\n### Marker by marker, joint BA\n\n"
            "World axes; the nodes are the pictures' labels.\n\n"
            "| node | ID | true x, y (cm) | error x, y (cm) | error (cm) "
            "|\n|---|---|---|---|---|\n";
      for (const MarkerError& m : jo.truth->marker_errors) {
        md << "| " << m.key << " | " << m.id << " | " << Cm(m.true_xy_m.x()) << ", "
           << Cm(m.true_xy_m.y()) << " | " << Cm(m.error_xy_m.x()) << ", " << Cm(m.error_xy_m.y())
           << " | " << Cm(m.error_xy_m.norm()) << " |\n";
      }
    }
  }
  if (!r.files.empty()) {
    md << "\n## Files\n\n";
    for (const std::string& f : r.files) md << "- `" << f << "`\n";
  }
  return md.str();
}

std::string TumTrajectory(const std::vector<StampedPose>& poses) {
  std::ostringstream out;
  out << "# timestamp tx ty tz qx qy qz qw (TUM; metres, seconds of robot time)\n";
  char line[160];
  for (const StampedPose& p : poses) {
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", p.t, p.pose.x, p.pose.y,
                  std::sin(p.pose.yaw / 2.0), std::cos(p.pose.yaw / 2.0));
    out << line;
  }
  return out.str();
}

std::string DetectionsTable(const std::vector<explore::PhotoRecord>& photos) {
  std::ostringstream out;
  out << "photo\tstamp_s\tpan_deg\tpose\tid\tindex";
  for (int i = 1; i <= markers::kPointsPerMarker; ++i) out << "\tu" << i << "\tv" << i;
  out << "\tcentroid_u\tcentroid_v\ttx_m\tty_m\ttz_m\trx_rad\try_rad\trz_rad\trms_px\tambiguity\n";
  char buffer[64];
  const auto number = [&](double v, const char* format = "%.4f") {
    std::snprintf(buffer, sizeof buffer, format, v);
    out << '\t' << buffer;
  };
  for (const explore::PhotoRecord& photo : photos) {
    for (const markers::MarkerDetection& d : photo.detections) {
      out << photo.number;
      number(photo.stamp_s, "%.3f");
      number(photo.pan_rad * 180.0 / M_PI, "%.1f");
      out << '\t' << explore::PoseSourceName(photo.source) << '\t' << d.id << '\t'
          << d.index_in_photo;
      for (const Eigen::Vector2d& p : d.points) {
        number(p.x(), "%.3f");
        number(p.y(), "%.3f");
      }
      number(d.centroid.x(), "%.3f");
      number(d.centroid.y(), "%.3f");
      const Eigen::Vector3d& t = d.T_camera_marker.translation();
      const Eigen::AngleAxisd r(d.T_camera_marker.linear());
      const Eigen::Vector3d rv = r.axis() * r.angle();
      for (int i = 0; i < 3; ++i) number(t[i]);
      for (int i = 0; i < 3; ++i) number(rv[i]);
      number(d.rms_px, "%.3f");
      number(d.ambiguity, "%.3f");
      out << '\n';
    }
  }
  return out.str();
}

}  // namespace otslam::mission
