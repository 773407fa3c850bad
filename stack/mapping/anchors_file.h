// The anchors file (docs/map-files.md): landmarks whose positions are known from elsewhere, the
// paper's satellite-tagged poles (section 4.3). `sws world generate` writes one per world.
//
//   anchors:
//     - name: "block 1,1 corner, lamp_post 17"
//       latitude_deg: 40.6061234       # or x_m / y_m in the map frame
//       longitude_deg: -75.3791234
//       sigma_m: 0.3                   # of each coordinate
//       landmark_id: 12                # optional: the M_v1 landmark it tags (else the nearest)
#pragma once

#include <filesystem>
#include <vector>

#include "stack/common/map_frame.h"
#include "stack/mapping/landmark.h"
#include "stack/mapping/map_files.h"

namespace sws::mapping {

struct AnchorsFile {
  MapIdentity identity;  // the file's world and seed, when it names them
  std::vector<Anchor> anchors;
};

// Throws InputError naming the file, line and key for a malformed file, an anchor with neither
// lat/lon nor x/y, or a non-positive sigma.
AnchorsFile LoadAnchors(const std::filesystem::path& file, const MapFrame& frame);

// `count` of the anchors spread over the map (farthest-point sampling from the first), for
// studies of how the map's error depends on their number; all of them when count >= size.
std::vector<Anchor> SpreadAnchors(const std::vector<Anchor>& anchors, int count);

// Throws InputError naming the anchor when its landmark_id is not in `v1`.
void CheckAnchorIds(const std::vector<Anchor>& anchors, const LandmarkMap& v1, const std::string& source);

}  // namespace sws::mapping
