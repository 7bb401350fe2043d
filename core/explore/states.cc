#include "core/explore/states.h"

namespace otslam::explore {

const char* StateName(State state) {
  switch (state) {
    case State::kIn:
      return "C_in";
    case State::kA:
      return "C_a";
    case State::kB:
      return "C_b";
    case State::kC:
      return "C_c";
    case State::kD:
      return "C_d";
    case State::kE:
      return "C_e";
    case State::kF:
      return "C_f";
    case State::kG:
      return "C_g";
    case State::kH:
      return "C_h";
    case State::kI:
      return "C_i";
    case State::kJ:
      return "C_j";
    case State::kK:
      return "C_k";
    case State::kL:
      return "C_l";
    case State::kM:
      return "C_m";
    case State::kFin:
      return "C_fin";
  }
  return "C_?";
}

const char* StateDescription(State state) {
  switch (state) {
    case State::kIn:
      return "check the robot";
    case State::kA:
      return "photo";
    case State::kB:
      return "detections";
    case State::kC:
      return "ultrasonic check";
    case State::kD:
      return "reference marker";
    case State::kE:
      return "orientation check";
    case State::kF:
      return "lateral check";
    case State::kG:
      return "localise";
    case State::kH:
      return "map update";
    case State::kI:
      return "lateral adjust";
    case State::kJ:
      return "orientation adjust";
    case State::kK:
      return "advance or evade";
    case State::kL:
      return "advance";
    case State::kM:
      return "evasion";
    case State::kFin:
      return "end";
  }
  return "?";
}

State Next(State state, const Facts& facts) {
  if (facts.hal_error) return State::kFin;
  switch (state) {
    case State::kIn:
      return facts.robot_ready ? State::kA : State::kFin;
    case State::kA:
      if (facts.finished) return State::kFin;
      return facts.markers_in_photo ? State::kB : State::kC;
    case State::kB:
      return State::kD;
    case State::kC:
      if (facts.finished) return State::kFin;
      return facts.range_too_close ? State::kM : State::kL;
    case State::kD:
      return State::kE;
    case State::kE:
      return facts.orientation_adjust ? State::kJ : State::kF;
    case State::kF:
      return facts.lateral_adjust ? State::kI : State::kG;
    case State::kG:
      return State::kH;
    case State::kH:
      return State::kK;
    case State::kK:
      if (facts.finished) return State::kFin;
      return facts.too_close || facts.range_too_close ? State::kM : State::kL;
    case State::kI:
    case State::kJ:
    case State::kL:
    case State::kM:
      return State::kA;
    case State::kFin:
      return State::kFin;
  }
  return State::kFin;
}

}  // namespace otslam::explore
