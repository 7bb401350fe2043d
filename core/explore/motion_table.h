// The thesis controls motion by time alone, so what a timed primitive does comes from its
// measured tables (digest section 4): seconds against a mean distance or angle. The explorer
// reads them both ways: what a duration will do (to predict its pose) and which duration does
// a wanted amount (Algorithm 1's "largest tabulated step not beyond the remaining distance").
#pragma once

#include <string>
#include <vector>

#include "core/io/yaml_fields.h"

namespace otslam::explore {

struct MotionTable {
  struct Row {
    double seconds = 0.0;
    double amount = 0.0;  // metres or radians, whichever the table is about
  };
  std::vector<Row> rows;  // increasing in both columns

  // Linear between rows, proportional below the first, extrapolated past the last.
  double AmountFor(double seconds) const;
  // The longest tabulated duration whose amount does not exceed `amount`; the shortest row
  // when even that is too much.
  double LongestStepWithin(double amount) const;
  // The inverse of AmountFor: the duration that does `amount` (zero for no amount).
  double SecondsFor(double amount) const;
  bool IsValid(std::string* error) const;
};

// A table from a config file: rows of [seconds, amount], the amount times `unit` (the file's
// centimetres or degrees to SI). Fails on `field` when the table is not valid.
MotionTable ReadMotionTable(const io::YamlField& field, double unit);

// Table 3.5 ("Avance"): straight advance, metres.
MotionTable ThesisAdvanceTable();
// Table 3.3 ("Giro"): turn in place, radians.
MotionTable ThesisTurnTable();

}  // namespace otslam::explore
