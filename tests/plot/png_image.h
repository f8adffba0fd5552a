// Test helper: a PNG read back with libpng as 8-bit RGBA, to check size and content of plots.
#pragma once

#include <png.h>

#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace cartpole::testing {

struct PngImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4

  // Distinct RGB colours.
  size_t distinct_colours() const {
    std::set<std::uint32_t> colours;
    for (size_t i = 0; i + 3 < rgba.size(); i += 4) colours.insert(rgba[i] << 16 | rgba[i + 1] << 8 | rgba[i + 2]);
    return colours.size();
  }
  size_t count(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    size_t n = 0;
    for (size_t i = 0; i + 3 < rgba.size(); i += 4) n += rgba[i] == r && rgba[i + 1] == g && rgba[i + 2] == b;
    return n;
  }
};

inline PngImage read_png(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    throw std::runtime_error(path + ": not a readable PNG: " + image.message);
  }
  image.format = PNG_FORMAT_RGBA;
  PngImage result;
  result.width = static_cast<int>(image.width);
  result.height = static_cast<int>(image.height);
  result.rgba.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, result.rgba.data(), 0, nullptr) == 0) {
    throw std::runtime_error(path + ": PNG decode failed: " + image.message);
  }
  return result;
}

}  // namespace cartpole::testing
