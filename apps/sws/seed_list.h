// Seed lists on the command line: "1001-1010", "1,2,5" or both ("1-3,7").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sws::app {

// The seeds in order, ranges expanded. Throws InputError naming `option` and the bad part for
// anything else (an empty item, a range that runs backwards, a seed listed twice).
std::vector<uint64_t> ParseSeedList(const std::string& text, const std::string& option);

}  // namespace sws::app
