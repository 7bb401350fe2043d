// The client's states of the thesis (section 3.5.3, Fig. 3.12), named as there, and the rules
// that move between them. The rules are a pure function of what the state's work found out
// (Facts), so they can be read and tested apart from the robot; explorer.cc does the work.
//
//   C_in  check the robot                          -> C_a, or C_fin when it is not there
//   C_a   end reached? else photo                  -> C_fin | C_b (markers) | C_c (none)
//   C_b   take the photo's detections              -> C_d
//   C_c   end reached (ours)? else ultrasonic check -> C_fin | C_m (nearer than threshold) | C_l
//   C_d   keep detections, pick the reference      -> C_e
//   C_e   orientation adjust needed?               -> C_j | C_f
//   C_f   lateral adjust needed?                   -> C_i | C_g
//   C_g   localise (eq. 3.4, or 3.5-3.6)           -> C_h
//   C_h   update the map                           -> C_k
//   C_i   lateral adjust                           -> C_a
//   C_j   orientation adjust                       -> C_a
//   C_k   end reached (ours)? else can it advance? -> C_fin | C_m | C_l
//   C_l   advance                                  -> C_a
//   C_m   evasion (with a camera pan to verify)    -> C_a
//   C_fin stop; the caller saves the lists and the map
// Any HAL error goes to C_fin (the motors are stopped first).
#pragma once

namespace otslam::explore {

enum class State { kIn, kA, kB, kC, kD, kE, kF, kG, kH, kI, kJ, kK, kL, kM, kFin };

// "C_in", "C_a", ... "C_fin".
const char* StateName(State state);
// What the state does, in a few words, for logs.
const char* StateDescription(State state);

struct Facts {
  bool hal_error = false;
  bool robot_ready = true;          // C_in
  bool finished = false;            // C_a, C_c, C_k: the end condition holds
  bool markers_in_photo = false;    // C_a
  bool range_too_close = false;     // C_c and C_k: ultrasonic below its threshold
  bool orientation_adjust = false;  // C_e
  bool lateral_adjust = false;      // C_f
  bool too_close = false;           // C_k: reference (or an obstacle ahead) within the distance
};

State Next(State state, const Facts& facts);

}  // namespace otslam::explore
