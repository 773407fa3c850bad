#include "sim/plot/image.h"

#include <png.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include "stack/common/error.h"

namespace sws::sim {
namespace {

// A temporary name beside `file`, unique per process and call, hidden (leading dot).
std::filesystem::path TemporaryPathBeside(const std::filesystem::path& file) {
  static std::atomic<uint64_t> counter{0};
  // Appended piecewise: GCC 12 gives a false -Wrestrict on `"." + std::string`.
  std::string name(1, '.');
  name += file.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter.fetch_add(1));
  return file.parent_path() / name;
}

}  // namespace

void WritePng(const Image& image, const std::filesystem::path& file) {
  SWS_CHECK(image.width > 0 && image.height > 0, "WritePng: image has no pixels");
  SWS_CHECK(
      image.rgb.size() == static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 3,
      "WritePng: rgb size does not match width * height * 3");

  const std::filesystem::path folder = file.parent_path().empty() ? "." : file.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    const bool exists = std::filesystem::exists(folder, ec);
    throw InputError("cannot write PNG " + file.string() + ": folder " + folder.string() +
                     (exists ? " is not a folder" : " does not exist"));
  }
  if (file.filename().empty()) {
    throw InputError("cannot write PNG " + file.string() + ": not a file name");
  }

  const std::filesystem::path temp = TemporaryPathBeside(file);
  FILE* out = std::fopen(temp.c_str(), "wb");
  if (out == nullptr) {
    throw InputError("cannot write PNG " + file.string() + ": folder " + folder.string() +
                     " is not writable (" + std::strerror(errno) + ")");
  }

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const bool encoded = png_image_write_to_stdio(&png, out, /*convert_to_8bit=*/0, image.rgb.data(),
                                                /*row_stride=*/image.width * 3, nullptr) != 0;
  const std::string png_message = png.message;
  png_image_free(&png);
  const bool flushed = std::fflush(out) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(out) == 0;

  std::string failure;
  if (!encoded) {
    failure = "PNG encoding failed: " + png_message;
  } else if (!flushed || !closed) {
    failure = std::string("write failed: ") + std::strerror(flushed ? errno : flush_errno);
  } else {
    std::filesystem::rename(temp, file, ec);
    if (ec) failure = "rename failed: " + ec.message();
  }
  if (!failure.empty()) {
    std::filesystem::remove(temp, ec);
    throw InputError("cannot write PNG " + file.string() + ": " + failure);
  }
}

Image ReadPng(const std::filesystem::path& file) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, file.c_str()) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError("cannot read PNG " + file.string() + ": " + message);
  }
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.assign(PNG_IMAGE_SIZE(png), 0);  // zeros: any alpha composites onto black
  if (png_image_finish_read(&png, nullptr, image.rgb.data(), /*row_stride=*/image.width * 3,
                            nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError("cannot read PNG " + file.string() + ": " + message);
  }
  return image;
}

}  // namespace sws::sim
