// Image files: float OpenEXR with named channels (data: irradiance in W/m^2,
// relative errors) and 8-bit RGB PNG (for looking at). Both are encoded in
// memory and written atomically (io/atomic_file.h): a temporary in the
// destination's directory renamed into place, so a failure leaves nothing
// behind and an earlier file as it was. OpenEXR and libpng headers stay in
// io/image.cpp.
//
// Pixels are row-major, the top row first: pixel (x, y) is at y * width + x.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace isolux {

// One channel of a float image: width * height values.
struct ImageChannel {
  std::string name;  // e.g. "E", or "R", "G", "B"
  std::vector<float> values;
};

// A 32-bit float OpenEXR (scanlines, ZIP compression) holding the channels
// (16-bit half floats with `half`). Throws InputError(path, "", ...) if the
// file cannot be written, and ISOLUX_CHECK fails on a channel of the wrong
// size or no channel at all.
void writeExr(const std::string& path, int width, int height,
              std::span<const ImageChannel> channels, bool half = false);

// An OpenEXR file read back: every channel as float, in the file's
// (alphabetical) order. Throws InputError(path, "", ...) if it cannot be read.
struct ExrImage {
  int width = 0, height = 0;
  std::vector<ImageChannel> channels;
  // The channel called `name`, or nullptr.
  const ImageChannel* channel(const std::string& name) const {
    for (const ImageChannel& c : channels)
      if (c.name == name) return &c;
    return nullptr;
  }
};
ExrImage readExr(const std::string& path);

// An 8-bit sRGB PNG: rgb8 holds width * height * 3 bytes (R, G, B per pixel).
void writePng(const std::string& path, int width, int height, std::span<const std::uint8_t> rgb8);
// The same PNG's bytes, in memory (for an SVG's embedded image).
std::string pngBytes(int width, int height, std::span<const std::uint8_t> rgb8);

}  // namespace isolux
