// The thesis's measured timing tables (Tables 3.3, 3.4, 3.5; core/motion/data/
// thesis_motion_tables.csv holds them with their source) and the bar a reproduction is held to:
// for every row the reproduced mean within the measured sd (or 2 degrees / 1 cm, whichever is
// larger) and the reproduced sd within a factor of 2 of the measured one. The simulator's runs
// and the overhead camera's measurements of the real robot are both read against it.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hal/drive.h"

namespace otslam::motion {

enum class MotionKind { kTurn = 0, kArc = 1, kStraight = 2 };
inline constexpr std::array<MotionKind, 3> kMotionKinds = {MotionKind::kTurn, MotionKind::kArc,
                                                           MotionKind::kStraight};

const char* MotionKindName(MotionKind kind);  // "turn", "arc", "straight" (the CSV file names)
// The primitive the thesis measured: turn left in place, arc left, forward.
hal::Motion PrimitiveOf(MotionKind kind);

// One duration's statistics. Degrees: heading change (left positive). Centimetres: for turn
// and arc the back marker's displacement along the robot's initial heading (the thesis's "Y
// displacement"), for straight the distance travelled.
struct MotionRow {
  double t_s = 0.0;
  double deg_mean = 0.0, deg_sd = 0.0;
  double cm_mean = 0.0, cm_sd = 0.0;
  bool has_deg = true;  // Table 3.5 has no degree columns
};

struct MotionTable {
  MotionKind kind = MotionKind::kTurn;
  std::vector<MotionRow> rows;
};

// Indexed by MotionKind.
const std::array<MotionTable, 3>& ThesisMotionTables();
// Parses the CSV format above; throws io::InputError naming `origin` and the line.
std::array<MotionTable, 3> ParseMotionTablesCsv(const std::string& text, const std::string& origin);
// A robot's own tables: `dir`/turn.csv, arc.csv and straight.csv as `otslam characterize --out`
// writes them (RowsToCsv), durations increasing. Throws io::InputError naming the file and line.
std::array<MotionTable, 3> LoadMotionTables(const std::filesystem::path& dir);

// The quantity the bar compares: degrees for turn and arc, centimetres for straight.
struct BarQuantity {
  double mean = 0.0;
  double sd = 0.0;
};
BarQuantity BarQuantityOf(MotionKind kind, const MotionRow& row);

struct BarVerdict {
  bool mean_ok = false;
  bool sd_ok = false;
  double mean_tolerance = 0.0;  // max(measured sd, 2 deg or 1 cm)
  bool ok() const { return mean_ok && sd_ok; }
};
BarVerdict CheckBar(MotionKind kind, const MotionRow& measured, const MotionRow& simulated);

// CSV with the header t_s,deg_mean,deg_sd,cm_mean,cm_sd (what characterize writes).
std::string RowsToCsv(const std::vector<MotionRow>& rows);
// The table in the thesis's form, reproduced beside measured, with the bar's verdict per row;
// `reproduced_by` heads the reproduced columns ("simulated", "this robot"), `measured_by` the
// measured ones ("thesis", "yours").
std::string FormatComparison(MotionKind kind, const std::vector<MotionRow>& reproduced,
                             const std::string& reproduced_by, const MotionTable& measured,
                             const std::string& measured_by);

// How many reproduced rows meet the bar against the measured row of the same duration, and how
// many had one to be held against.
struct BarCount {
  int met = 0;
  int compared = 0;
};
BarCount CountBar(MotionKind kind, const MotionTable& measured,
                  const std::vector<MotionRow>& reproduced);
// The same over the three tables, `reproduced` indexed by MotionKind.
BarCount CountBar(const std::array<MotionTable, 3>& measured,
                  const std::array<std::vector<MotionRow>, 3>& reproduced);

}  // namespace otslam::motion
