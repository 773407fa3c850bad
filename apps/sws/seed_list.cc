#include "apps/sws/seed_list.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "stack/common/error.h"

namespace sws::app {

namespace {

uint64_t ParseSeed(const std::string& text, const std::string& option, const std::string& item) {
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw InputError(fmt::format("{}: '{}' is not a seed (a whole number) or a range of seeds (A-B)", option, item));
  return v;
}

}  // namespace

std::vector<uint64_t> ParseSeedList(const std::string& text, const std::string& option) {
  std::vector<uint64_t> seeds;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    const size_t dash = item.find('-');
    if (dash == std::string::npos) {
      seeds.push_back(ParseSeed(item, option, item));
    } else {
      const uint64_t from = ParseSeed(item.substr(0, dash), option, item), to = ParseSeed(item.substr(dash + 1), option, item);
      if (to < from) throw InputError(fmt::format("{}: the range '{}' runs backwards", option, item));
      if (to - from >= 100000) throw InputError(fmt::format("{}: the range '{}' has more than 100000 seeds", option, item));
      for (uint64_t s = from; s <= to; ++s) seeds.push_back(s);
    }
    begin = comma + 1;
  }
  std::vector<uint64_t> sorted = seeds;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice != sorted.end()) throw InputError(fmt::format("{}: seed {} is listed twice", option, *twice));
  return seeds;
}

}  // namespace sws::app
