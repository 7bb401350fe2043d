#include "core/explore/motion_table.h"

#include <cassert>
#include <cmath>

namespace otslam::explore {

double MotionTable::AmountFor(double seconds) const {
  assert(!rows.empty());
  if (seconds <= rows.front().seconds) return rows.front().amount * seconds / rows.front().seconds;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (seconds <= rows[i].seconds || i + 1 == rows.size()) {
      const Row& a = rows[i - 1];
      const Row& b = rows[i];
      return a.amount + (b.amount - a.amount) * (seconds - a.seconds) / (b.seconds - a.seconds);
    }
  }
  return rows.front().amount * seconds / rows.front().seconds;  // a single row
}

double MotionTable::LongestStepWithin(double amount) const {
  assert(!rows.empty());
  double seconds = rows.front().seconds;
  for (const Row& row : rows) {
    if (row.amount <= amount) seconds = row.seconds;
  }
  return seconds;
}

double MotionTable::SecondsFor(double amount) const {
  assert(!rows.empty());
  if (amount <= 0.0) return 0.0;
  if (amount <= rows.front().amount) return rows.front().seconds * amount / rows.front().amount;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (amount <= rows[i].amount || i + 1 == rows.size()) {
      const Row& a = rows[i - 1];
      const Row& b = rows[i];
      return a.seconds + (b.seconds - a.seconds) * (amount - a.amount) / (b.amount - a.amount);
    }
  }
  return rows.front().seconds * amount / rows.front().amount;  // a single row
}

bool MotionTable::IsValid(std::string* error) const {
  if (rows.empty()) {
    *error = "the table has no rows";
    return false;
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!(rows[i].seconds > 0.0) || !(rows[i].amount > 0.0) || !std::isfinite(rows[i].seconds) ||
        !std::isfinite(rows[i].amount)) {
      *error = "row " + std::to_string(i + 1) + " needs a positive time and amount";
      return false;
    }
    if (i > 0 && (rows[i].seconds <= rows[i - 1].seconds || rows[i].amount <= rows[i - 1].amount)) {
      *error = "rows must increase in time and amount (row " + std::to_string(i + 1) + ")";
      return false;
    }
  }
  return true;
}

MotionTable ThesisAdvanceTable() {
  // Thesis Table 3.5, centimetres.
  const double cm[] = {3.25, 7.75, 13.1, 18.8, 23.4, 29.1, 34.95, 40.0, 44.95, 49.9};
  MotionTable table;
  for (int i = 0; i < 10; ++i) table.rows.push_back({0.1 * (i + 1), cm[i] / 100.0});
  return table;
}

MotionTable ThesisTurnTable() {
  // Thesis Table 3.3, degrees.
  const double deg[] = {8.41, 20.72, 37.06, 51.11, 70.00, 90.19, 105.96, 110.65, 129.88, 148.88};
  MotionTable table;
  for (int i = 0; i < 10; ++i) table.rows.push_back({0.1 * (i + 1), deg[i] * M_PI / 180.0});
  return table;
}

MotionTable ReadMotionTable(const io::YamlField& field, double unit) {
  MotionTable table;
  for (const io::YamlField& row : field.Elements()) {
    const std::vector<double> pair = row.Numbers(2);
    table.rows.push_back({pair[0], pair[1] * unit});
  }
  std::string why;
  if (!table.IsValid(&why)) field.Fail(why);
  return table;
}

}  // namespace otslam::explore
