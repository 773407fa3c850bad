#include "worlds/world_generator.h"

#include "worlds/buildings.h"
#include "worlds/ground.h"
#include "worlds/pedestrians.h"
#include "worlds/poles.h"
#include "worlds/route_network.h"
#include "worlds/street_furniture.h"
#include "worlds/street_layout.h"
#include "worlds/world_changes.h"

namespace sws::worlds {

World GenerateWorld(const WorldSpec& spec, uint64_t seed) {
  World world;
  world.spec = spec;
  world.spec.seed = seed;  // the spec a log records regenerates this world
  world.seed = seed;
  world.frame = MapFrame(spec.origin);
  LayOutStreets(world);
  BuildGround(world);

  // One stream per stage, so changing one stage never shifts another's draws.
  const RandomStream root(seed, "world:" + spec.name);
  RandomStream buildings = root.Derive("buildings");
  BuildBuildings(world, buildings);
  RandomStream poles = root.Derive("poles");
  PlacePoles(world, poles);
  for (const Pole& p : world.poles) AppendPoleGeoms(world, p, world.geoms);
  RandomStream furniture = root.Derive("furniture");
  PlaceStreetFurniture(world, furniture);
  RandomStream pedestrians = root.Derive("pedestrians");
  PlacePedestrians(world, pedestrians);
  RandomStream changes = root.Derive("changes");
  ApplyWorldChanges(world, changes);
  BuildRouteNetwork(world);
  return world;
}

std::filesystem::path WorldSpecPath(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml")) return name_or_path;
  return std::filesystem::path(SWS_SOURCE_DIR) / "worlds" / (name_or_path + ".yaml");
}

World LoadAndGenerateWorld(const std::filesystem::path& spec_file, std::optional<uint64_t> seed) {
  const WorldSpec spec = LoadWorldSpec(spec_file);
  return GenerateWorld(spec, seed.value_or(spec.seed));
}

}  // namespace sws::worlds
