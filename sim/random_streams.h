// The simulator's random numbers come from separate generators, one per source of chance (the
// motion's per-command variation, the robot camera's noise, the other cameras' noise, the
// ultrasonic sensor, each fault), so that one source drawing more or fewer numbers leaves the
// others' draws alone: a photo added to a run (the overhead rig's floor photos, a scenario that
// looks once more) does not change the robot's motions, and switching a fault on does not
// change the sensors' noise.
//
// The rule, fixed and documented (scenarios/README.md): the stream named `name` of the run
// seeded `seed` is std::mt19937_64 seeded by std::seed_seq{seed's low 32 bits, seed's high 32
// bits, FNV-1a-64(name)'s low 32 bits, its high 32 bits}. std::seed_seq's algorithm is fixed by
// the C++ standard, so the streams are the same on every platform.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace otslam::sim {

// The streams' names.
inline constexpr std::string_view kMotionStream = "motion";          // per-command variation
inline constexpr std::string_view kCameraStream = "camera";          // the robot camera's noise
inline constexpr std::string_view kViewStream = "view";              // other cameras' noise
inline constexpr std::string_view kUltrasonicStream = "ultrasonic";  // noise and missed echoes
inline constexpr std::string_view kEchoFaultStream = "fault/ultrasonic";
inline constexpr std::string_view kPhotoFaultStream = "fault/camera";
inline constexpr std::string_view kServoFaultStream = "fault/servo";
inline constexpr std::string_view kBlurFaultStream = "fault/blur";

// The generator of stream `name` for the run seeded `seed` (the rule above).
std::mt19937_64 RandomStream(std::uint64_t seed, std::string_view name);

}  // namespace otslam::sim
