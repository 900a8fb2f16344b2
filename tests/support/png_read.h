// Reading a PNG back in tests (libpng's simplified API), to check what the
// project wrote. Link the test with PNG::PNG.
#pragma once

#include <png.h>

#include <cstdint>
#include <string>
#include <vector>

namespace isolux::testing {

struct DecodedPng {
  bool ok = false;      // the file opened and decoded
  std::string message;  // libpng's message when not
  unsigned width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 8-bit RGB, rows top to bottom
};

// The PNG at `path` as 8-bit RGB.
inline DecodedPng readPng(const std::string& path) {
  DecodedPng d;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    d.message = image.message;
    return d;
  }
  d.width = image.width;
  d.height = image.height;
  image.format = PNG_FORMAT_RGB;
  d.rgb.resize(PNG_IMAGE_SIZE(image));
  d.ok = png_image_finish_read(&image, nullptr, d.rgb.data(), 0, nullptr) != 0;
  if (!d.ok) d.message = image.message;
  return d;
}

}  // namespace isolux::testing
