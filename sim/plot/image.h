// An 8-bit RGB image and its PNG file form. WritePng never leaves a partial file behind: it
// writes a temporary file in the destination folder and renames it into place.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace sws::sim {

struct Image {
  int width = 0;
  int height = 0;
  // Row-major, top row first, 3 bytes (R, G, B) per pixel: size is width * height * 3.
  std::vector<uint8_t> rgb;

  // Pointer to the 3 bytes of pixel (col, row); row 0 is the top row. No bounds check.
  const uint8_t* Pixel(int col, int row) const {
    return rgb.data() +
           (static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col)) * 3;
  }
};

// Writes `image` as an 8-bit RGB PNG. Throws sws::InputError naming the path when the folder
// does not exist or is not writable, or when the write fails; on failure no file is left at
// `file` (an existing file there is left untouched). `image` must be well formed (checked).
void WritePng(const Image& image, const std::filesystem::path& file);

// Reads any PNG and converts it to 8-bit RGB (alpha is dropped, composited on black).
// Throws sws::InputError naming the path when it cannot be read or decoded.
Image ReadPng(const std::filesystem::path& file);

}  // namespace sws::sim
