#include "core/mission/scenario.h"

#include "core/io/yaml_fields.h"

namespace otslam::mission {

Scenario LoadScenario(const std::filesystem::path& file) {
  const io::YamlField root = io::YamlField::LoadFile(file);
  root.ExpectOnlyKeys({"name", "description", "sim", "faults", "mission", "expect"});
  Scenario s;
  s.file = file;
  s.name = root.StringOr("name", file.stem().string());
  s.description = root.StringOr("description", "");
  root.Required("sim");  // the sim backend reads it; a scenario without one cannot run

  const io::YamlField mission = root.Required("mission");
  mission.ExpectOnlyKeys({"type", "config", "explore", "camera", "navigate"});
  s.mission = mission.Required("type").Choice({"explore", "navigate", "relocalise"});
  if (s.mission != "explore") {
    s.navigate =
        navigate::LoadNavigateMission(mission.Required("navigate"), s.mission == "relocalise");
  } else if (mission.Has("navigate")) {
    mission.Required("navigate").Fail("only navigate and relocalise missions take this section");
  }
  if (auto config = mission.Optional("config")) {
    s.explore = explore::LoadExploreOptions(io::YamlField::LoadFile(config->Path()));
  }
  if (auto inline_options = mission.Optional("explore")) {
    if (mission.Has("config")) {
      inline_options->Fail("give the explore options either in a config file or inline, not both");
    }
    s.explore = explore::LoadExploreOptions(*inline_options);
  }
  if (auto camera = mission.Optional("camera")) s.camera = camera->Path();

  if (auto expect = root.Optional("expect")) {
    expect->ExpectOnlyKeys({"completed", "no_collision", "min_markers", "max_marker_error_m",
                            "max_marker_rms_m", "max_extent_error", "goal_within_m",
                            "min_relocalised", "stops_because"});
    Expectations& e = s.expect;
    e.completed = expect->BoolOr("completed", e.completed);
    e.no_collision = expect->BoolOr("no_collision", e.no_collision);
    if (auto n = expect->Optional("min_markers")) e.min_markers = n->Integer(0, 10000);
    if (auto v = expect->Optional("max_marker_error_m")) e.max_marker_error_m = v->PositiveNumber();
    if (auto v = expect->Optional("max_marker_rms_m")) e.max_marker_rms_m = v->PositiveNumber();
    if (auto v = expect->Optional("max_extent_error")) e.max_extent_error = v->PositiveNumber();
    if (auto v = expect->Optional("goal_within_m")) e.goal_within_m = v->PositiveNumber();
    if (auto v = expect->Optional("min_relocalised")) e.min_relocalised = v->Integer(0, 1000);
    if (auto v = expect->Optional("stops_because")) {
      e.stops_because = v->String();
      if (e.stops_because->empty()) v->Fail("expected the text the end reason must contain");
      if (expect->BoolOr("completed", false)) {
        v->Fail("a run cannot both complete and stop; leave out completed: true");
      }
      e.completed = false;
    }
  }
  return s;
}

}  // namespace otslam::mission
