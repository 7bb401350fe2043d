// Files a run writes (map, logs, reports) must survive a crash at any moment: they are written
// to a temporary file beside the target, flushed to disk, then renamed over it, so a reader sees
// either the old complete file or the new complete file, never half of one.
#pragma once

#include <filesystem>
#include <string_view>

namespace otslam::io {

enum class Durability {
  // fsync before the rename: the file survives a power cut too. For what cannot be made again,
  // such as a map the real robot is building on a battery that may die.
  kPowerCut,
  // The rename alone: the file survives the program's crash or kill, not the machine's. For
  // what a simulated run writes as it goes (its map after every photo): the run is made again
  // from its seed, and each fsync waits 4-8 ms for the disk's journal (about half of a
  // thesis-test1 run's wall time, for 78 saves).
  kProcessCrash,
};

// Throws std::system_error (with the path) when the directory is not writable or the disk fails.
void WriteFileAtomically(const std::filesystem::path& file, std::string_view contents,
                         Durability durability = Durability::kPowerCut);

}  // namespace otslam::io
