// Reads a world file (worlds/README.md documents the schema) into a sim::World, checking
// everything a person can get wrong in one: every rejection is an io::InputError naming the
// file, the line and the field, and saying what was expected. Geometry is resolved here once
// (marker poses in the world frame), so the physics and the renderer read plain numbers.
#pragma once

#include <filesystem>

#include "core/io/yaml_fields.h"
#include "sim/world.h"

namespace otslam::sim {

// Throws io::InputError on a missing, malformed or inconsistent file.
World LoadWorld(const std::filesystem::path& file);
// The same for a file already parsed (tests, worlds embedded in scenarios).
World ParseWorld(const io::YamlField& root);

}  // namespace otslam::sim
