// OpenEXR and PNG writers (io/image.h). Both encode into memory, then hand
// the bytes to AtomicFile, so the atomic-write logic lives in one place.
#include "io/image.h"

#include <stdexcept>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>
#include <half.h>
#include <png.h>

#include <csetjmp>
#include <cstring>
#include <exception>

#include "core/error.h"
#include "io/atomic_file.h"

namespace isolux {

namespace {

void checkSize(int width, int height) {
  ISOLUX_CHECK(width > 0 && height > 0);
}

// Where libpng's callbacks leave the encoded bytes or the reason it failed.
// libpng is C: its error handler must not throw through it, so errors
// longjmp back to encodePng (libpng's own protocol) and are raised there.
struct PngSink {
  std::string bytes;
  char message[256] = "";
};

void pngFail(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  std::strncpy(sink->message, message, sizeof sink->message - 1);
  png_longjmp(png, 1);
}

void pngWarn(png_structp, png_const_charp) {}

void pngWrite(png_structp png, png_bytep data, png_size_t size) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  bool appended = true;
  try {
    sink->bytes.append(reinterpret_cast<const char*>(data), size);
  } catch (const std::exception&) {
    appended = false;
  }
  if (!appended) png_error(png, "out of memory");
}

void pngFlush(png_structp) {}

// Only trivially destructible locals between setjmp and the calls that may
// longjmp, as longjmp skips destructors.
bool encodePng(PngSink& sink, int width, int height, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, pngFail, pngWarn);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &sink, pngWrite, pngFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void writeExr(const std::string& path, int width, int height,
              std::span<const ImageChannel> channels, bool half) {
  checkSize(width, height);
  ISOLUX_CHECK(!channels.empty());
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  // The temporary first: an unwritable destination fails before encoding.
  AtomicFile file(path);
  std::string bytes;
  try {
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frame;
    // OpenEXR writes a channel only from a slice of its own type: half
    // channels get half copies.
    std::vector<std::vector<Imath::half>> halves;
    halves.reserve(channels.size());
    for (const ImageChannel& c : channels) {
      ISOLUX_CHECK_OP(c.values.size(), ==, pixels);
      header.channels().insert(c.name, Imf::Channel(half ? Imf::HALF : Imf::FLOAT));
      // OpenEXR's Slice takes a mutable pointer but only reads when writing.
      if (half) {
        halves.emplace_back(c.values.begin(), c.values.end());
        frame.insert(c.name, Imf::Slice(Imf::HALF, reinterpret_cast<char*>(halves.back().data()),
                                        sizeof(Imath::half),
                                        sizeof(Imath::half) * static_cast<std::size_t>(width)));
        continue;
      }
      frame.insert(
          c.name,
          Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(c.values.data())),
                     sizeof(float), sizeof(float) * static_cast<std::size_t>(width)));
    }
    Imf::StdOSStream stream;
    {
      // The line offset table is written when the OutputFile is destroyed.
      Imf::OutputFile out(stream, header);
      out.setFrameBuffer(frame);
      out.writePixels(height);
    }
    bytes = stream.str();
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("cannot encode OpenEXR: ") + e.what());
  }
  file.write(bytes);
  file.commit();
}

ExrImage readExr(const std::string& path) {
  ExrImage image;
  try {
    Imf::InputFile in(path.c_str());
    const Imath::Box2i window = in.header().dataWindow();
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    const auto w = static_cast<std::size_t>(image.width);
    const std::size_t pixels = w * static_cast<std::size_t>(image.height);
    for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it)
      image.channels.push_back({it.name(), std::vector<float>(pixels)});
    Imf::FrameBuffer frame;
    for (ImageChannel& c : image.channels) {
      // The slice's base is where pixel (0, 0) of the data window would be.
      char* base = reinterpret_cast<char*>(c.values.data()) -
                   (static_cast<std::ptrdiff_t>(window.min.x) +
                    static_cast<std::ptrdiff_t>(window.min.y) * static_cast<std::ptrdiff_t>(w)) *
                       static_cast<std::ptrdiff_t>(sizeof(float));
      frame.insert(c.name, Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * w));
    }
    in.setFrameBuffer(frame);
    in.readPixels(window.min.y, window.max.y);
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("cannot be read as OpenEXR: ") + e.what());
  }
  return image;
}

std::string pngBytes(int width, int height, std::span<const std::uint8_t> rgb8) {
  checkSize(width, height);
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  ISOLUX_CHECK_OP(rgb8.size(), ==, stride * static_cast<std::size_t>(height));
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (std::size_t y = 0; y < rows.size(); ++y)
    rows[y] = const_cast<png_bytep>(rgb8.data() + y * stride);  // libpng only reads them
  PngSink sink;
  // Encoding into memory fails only on an internal error (no I/O).
  if (!encodePng(sink, width, height, rows.data()))
    throw std::runtime_error(std::string("cannot encode PNG: ") + sink.message);
  return std::move(sink.bytes);
}

void writePng(const std::string& path, int width, int height, std::span<const std::uint8_t> rgb8) {
  checkSize(width, height);
  AtomicFile file(path);
  file.write(pngBytes(width, height, rgb8));
  file.commit();
}

}  // namespace isolux
