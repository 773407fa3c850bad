// GenerateWorld: a WorldSpec and a seed to a World, deterministically (same spec and seed, same
// world, bit for bit).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "worlds/world.h"

namespace sws::worlds {

// The world's spec is `spec` with its seed set to `seed`, so world.spec alone regenerates it.
World GenerateWorld(const WorldSpec& spec, uint64_t seed);

// A shipped world's spec file ("tiny" -> <source tree>/worlds/tiny.yaml), or the argument itself
// when it is a path.
std::filesystem::path WorldSpecPath(const std::string& name_or_path);
// Loads a spec file (strictly; InputError on bad input) and generates it with `seed`, by default
// the spec's own.
World LoadAndGenerateWorld(const std::filesystem::path& spec_file, std::optional<uint64_t> seed = std::nullopt);

}  // namespace sws::worlds
