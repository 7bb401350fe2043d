// Files a run writes (map, logs, reports) must survive a crash at any moment: they are written
// to a temporary file beside the target, flushed to disk, then renamed over it, so a reader sees
// either the old complete file or the new complete file, never half of one.
#pragma once

#include <filesystem>
#include <string_view>

namespace otslam::io {

// Throws std::system_error (with the path) when the directory is not writable or the disk fails.
void WriteFileAtomically(const std::filesystem::path& file, std::string_view contents);

}  // namespace otslam::io
