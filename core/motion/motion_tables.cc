#include "core/motion/motion_tables.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/io/input_error.h"

namespace otslam::motion {

extern const char* const kThesisMotionTablesCsv;

const char* MotionKindName(MotionKind kind) {
  switch (kind) {
    case MotionKind::kTurn:
      return "turn";
    case MotionKind::kArc:
      return "arc";
    case MotionKind::kStraight:
      return "straight";
  }
  return "unknown";
}

hal::Motion PrimitiveOf(MotionKind kind) {
  switch (kind) {
    case MotionKind::kTurn:
      return hal::Motion::kTurnLeft;
    case MotionKind::kArc:
      return hal::Motion::kArcLeft;
    case MotionKind::kStraight:
      return hal::Motion::kForward;
  }
  return hal::Motion::kStop;
}

namespace {

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

const MotionRow* FindRow(const MotionTable& table, double t_s) {
  for (const MotionRow& row : table.rows) {
    if (std::abs(row.t_s - t_s) < 1e-9) return &row;
  }
  return nullptr;
}

// One row's five numbers from `cells` (t_s, deg_mean, deg_sd, cm_mean, cm_sd); empty degree
// cells mean a table without degrees (the thesis's Table 3.5).
template <typename Fail>
MotionRow ParseRowCells(const std::vector<std::string>& cells, size_t first, const Fail& fail) {
  double values[5];
  bool present[5];
  for (int i = 0; i < 5; ++i) {
    const std::string& cell = cells[first + i];
    present[i] = !cell.empty();
    values[i] = 0.0;
    if (!present[i]) continue;
    auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), values[i]);
    if (ec != std::errc() || ptr != cell.data() + cell.size() || !std::isfinite(values[i])) {
      fail("expected a number, got '" + cell + "'");
    }
  }
  if (!present[0] || !present[3] || !present[4] || present[1] != present[2]) {
    fail("t_s and the cm columns are required, the degree columns both or neither");
  }
  if (!(values[0] > 0) || values[2] < 0 || values[4] < 0) {
    fail("expected a duration t_s > 0 and standard deviations >= 0");
  }
  return {values[0], values[1], values[2], values[3], values[4], present[1]};
}

}  // namespace

std::array<MotionTable, 3> ParseMotionTablesCsv(const std::string& text,
                                                const std::string& origin) {
  std::array<MotionTable, 3> tables;
  for (MotionKind kind : kMotionKinds) tables[static_cast<int>(kind)].kind = kind;
  std::istringstream in(text);
  int line_number = 0;
  bool header_seen = false;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    auto fail = [&](const std::string& why) { throw io::InputError(origin, line_number, "", why); };
    if (!header_seen) {
      if (line != "table,t_s,deg_mean,deg_sd,cm_mean,cm_sd") fail("unexpected header");
      header_seen = true;
      continue;
    }
    const auto cells = SplitCommas(line);
    if (cells.size() != 6) fail("expected 6 comma-separated cells");
    MotionTable* table = nullptr;
    for (MotionKind kind : kMotionKinds) {
      if (cells[0] == MotionKindName(kind)) table = &tables[static_cast<int>(kind)];
    }
    if (!table) fail("unknown table '" + cells[0] + "' (expected turn, arc or straight)");
    table->rows.push_back(ParseRowCells(cells, 1, fail));
  }
  return tables;
}

std::array<MotionTable, 3> LoadMotionTables(const std::filesystem::path& dir) {
  std::array<MotionTable, 3> tables;
  for (MotionKind kind : kMotionKinds) {
    const std::filesystem::path file = dir / (std::string(MotionKindName(kind)) + ".csv");
    std::ifstream in(file);
    if (!in) {
      throw io::InputError(file, 0, "",
                           "cannot be read (expected turn.csv, arc.csv and straight.csv as "
                           "`otslam characterize --out` writes)");
    }
    MotionTable& table = tables[static_cast<int>(kind)];
    table.kind = kind;
    int line_number = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.pop_back();  // saved by a spreadsheet
      auto fail = [&](const std::string& why) { throw io::InputError(file, line_number, "", why); };
      if (line_number == 1) {
        if (line != "t_s,deg_mean,deg_sd,cm_mean,cm_sd") {
          fail("expected the header 't_s,deg_mean,deg_sd,cm_mean,cm_sd'");
        }
        continue;
      }
      if (line.empty()) continue;
      const auto cells = SplitCommas(line);
      if (cells.size() != 5) fail("expected 5 comma-separated cells");
      const MotionRow row = ParseRowCells(cells, 0, fail);
      if (!table.rows.empty() && row.t_s <= table.rows.back().t_s) {
        fail("expected the durations t_s in increasing order");
      }
      if (kind != MotionKind::kStraight && !row.has_deg) fail("expected the degree columns");
      if (!(BarQuantityOf(kind, row).sd > 0)) {
        fail(std::string("expected a ") + (kind == MotionKind::kStraight ? "cm_sd" : "deg_sd") +
             " > 0: the bar and the fit compare spreads (at least two runs that differ)");
      }
      table.rows.push_back(row);
    }
    if (table.rows.empty()) throw io::InputError(file, 0, "", "has no rows");
  }
  return tables;
}

const std::array<MotionTable, 3>& ThesisMotionTables() {
  static const std::array<MotionTable, 3> tables =
      ParseMotionTablesCsv(kThesisMotionTablesCsv, "core/motion/data/thesis_motion_tables.csv");
  return tables;
}

BarQuantity BarQuantityOf(MotionKind kind, const MotionRow& row) {
  if (kind == MotionKind::kStraight) return {row.cm_mean, row.cm_sd};
  return {row.deg_mean, row.deg_sd};
}

BarVerdict CheckBar(MotionKind kind, const MotionRow& measured, const MotionRow& simulated) {
  const BarQuantity m = BarQuantityOf(kind, measured);
  const BarQuantity s = BarQuantityOf(kind, simulated);
  BarVerdict verdict;
  verdict.mean_tolerance = std::max(m.sd, kind == MotionKind::kStraight ? 1.0 : 2.0);
  verdict.mean_ok = std::abs(s.mean - m.mean) <= verdict.mean_tolerance;
  verdict.sd_ok = s.sd >= m.sd / 2.0 && s.sd <= m.sd * 2.0;
  return verdict;
}

BarCount CountBar(MotionKind kind, const MotionTable& measured,
                  const std::vector<MotionRow>& reproduced) {
  BarCount count;
  for (const MotionRow& s : reproduced) {
    const MotionRow* m = FindRow(measured, s.t_s);
    if (!m) continue;
    ++count.compared;
    count.met += CheckBar(kind, *m, s).ok() ? 1 : 0;
  }
  return count;
}

BarCount CountBar(const std::array<MotionTable, 3>& measured,
                  const std::array<std::vector<MotionRow>, 3>& reproduced) {
  BarCount total;
  for (const MotionTable& table : measured) {
    const BarCount count = CountBar(table.kind, table, reproduced[static_cast<int>(table.kind)]);
    total.met += count.met;
    total.compared += count.compared;
  }
  return total;
}

std::string RowsToCsv(const std::vector<MotionRow>& rows) {
  std::string out = "t_s,deg_mean,deg_sd,cm_mean,cm_sd\n";
  char line[160];
  for (const MotionRow& r : rows) {
    std::snprintf(line, sizeof line, "%.2f,%.3f,%.3f,%.3f,%.3f\n", r.t_s, r.deg_mean, r.deg_sd,
                  r.cm_mean, r.cm_sd);
    out += line;
  }
  return out;
}

std::string FormatComparison(MotionKind kind, const std::vector<MotionRow>& reproduced,
                             const std::string& reproduced_by, const MotionTable& measured,
                             const std::string& measured_by) {
  static const char* kTitles[] = {"Table 3.3, turn in place (Giro)",
                                  "Table 3.4, arc turn (Avance-Giro)",
                                  "Table 3.5, straight (Avance)"};
  const bool straight = kind == MotionKind::kStraight;
  std::string out =
      std::string(kTitles[static_cast<int>(kind)]) + ": " + reproduced_by + " | measured\n";
  char line[200];
  // The measured columns' heading, `measured_by` cut or padded to the thesis's six characters.
  const std::string by = (measured_by + "      ").substr(0, 6);
  std::snprintf(line, sizeof line,
                straight ? "  t(s) |   deg    sd |   cm    sd || %s cm    sd | bar\n"
                         : "  t(s) |   deg    sd |  Y cm    sd || %s deg    sd  Y cm    sd | bar\n",
                by.c_str());
  out += line;
  for (const MotionRow& s : reproduced) {
    const MotionRow* m = FindRow(measured, s.t_s);
    std::snprintf(line, sizeof line, "  %4.2f | %6.2f %5.2f | %5.2f %5.2f ||", s.t_s, s.deg_mean,
                  s.deg_sd, s.cm_mean, s.cm_sd);
    out += line;
    if (!m) {
      out += " (no measured row)\n";
      continue;
    }
    const BarVerdict v = CheckBar(kind, *m, s);
    const char* verdict = v.ok()                   ? "ok"
                          : !v.mean_ok && !v.sd_ok ? "MEAN SD"
                          : !v.mean_ok             ? "MEAN"
                                                   : "SD";
    if (straight) {
      std::snprintf(line, sizeof line, "    %6.2f %5.2f | %s\n", m->cm_mean, m->cm_sd, verdict);
    } else {
      std::snprintf(line, sizeof line, "    %7.2f %5.2f %5.2f %5.2f | %s\n", m->deg_mean, m->deg_sd,
                    m->cm_mean, m->cm_sd, verdict);
    }
    out += line;
  }
  return out;
}

}  // namespace otslam::motion
