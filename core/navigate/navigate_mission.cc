#include "core/navigate/navigate_mission.h"

namespace otslam::navigate {

NavigateMission LoadNavigateMission(const io::YamlField& field, bool relocalise) {
  NavigateMission m;
  field.ExpectOnlyKeys({"config", "map", "goal", "route", "compare", "poses", "poses_seed"});
  if (auto config = field.Optional("config"))
    m.options = LoadNavigateOptions(io::YamlField::LoadFile(config->Path()));
  if (auto map = field.Optional("map")) m.map = map->Path();
  if (auto goal = field.Optional("goal")) {
    const std::vector<double> xy = goal->Numbers(2);
    m.goal = Eigen::Vector2d(xy[0], xy[1]);
  }
  if (auto route = field.Optional("route")) {
    for (const io::YamlField& p : route->Elements()) {
      const std::vector<double> xy = p.Numbers(2);
      m.route.emplace_back(xy[0], xy[1]);
    }
  }
  if (auto compare = field.Optional("compare")) {
    m.compare.clear();
    for (const io::YamlField& c : compare->Elements()) {
      m.compare.push_back(c.Choice({"variable", "constant"}) == "constant"
                              ? AdvanceMode::kConstant
                              : AdvanceMode::kVariable);
    }
    if (m.compare.empty()) compare->Fail("name at least one advance mode");
  }
  m.poses = field.IntegerOr("poses", m.poses);
  if (m.poses < 1 || m.poses > 1000) field.Required("poses").Fail("expected 1 to 1000 poses");
  m.poses_seed = static_cast<std::uint64_t>(field.IntegerOr("poses_seed", 1));
  if (!relocalise && !m.goal && m.route.empty())
    field.Fail("a navigate mission needs a goal: [x, y] or a route: [[x, y], ...]");
  return m;
}

}  // namespace otslam::navigate
