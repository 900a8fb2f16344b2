// Image files read back with the libraries that define them (OpenEXR's
// InputFile, libpng's simplified reader) give back every pixel written; a
// failed write leaves no file; and the colour maps keep their documented
// ends, order and saturation.
#include "io/image.h"
#include "tests/support/png_read.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/colour_map.h"
#include "tests/support/test_support.h"

namespace isolux {
namespace {

namespace fs = std::filesystem;

class IoImage : public testing::TempDirTest {
 protected:
  std::string listing() const { return testing::listDirectory(dir); }
};

// A width x height test pattern, distinct in every pixel and channel.
std::vector<float> pattern(int width, int height, float offset) {
  std::vector<float> v;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      v.push_back(offset + 0.25f * static_cast<float>(x) - 1e3f * static_cast<float>(y));
  return v;
}

TEST_F(IoImage, ExrReadsBackEveryChannelAndPixel) {
  constexpr int w = 7, h = 5;
  std::vector<ImageChannel> channels = {
      {"R", pattern(w, h, 0)}, {"G", pattern(w, h, 0.5f)}, {"B", pattern(w, h, 1e-7f)}};
  channels[0].values[3] = std::numeric_limits<float>::quiet_NaN();
  const std::string path = (dir / "rgb.exr").string();
  writeExr(path, w, h, channels);
  EXPECT_EQ(listing(), "rgb.exr");

  Imf::InputFile in(path.c_str());
  const Imath::Box2i window = in.header().dataWindow();
  ASSERT_EQ(window.max.x - window.min.x + 1, w);
  ASSERT_EQ(window.max.y - window.min.y + 1, h);
  Imf::FrameBuffer frame;
  std::vector<std::vector<float>> back(channels.size(), std::vector<float>(w * h));
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const Imf::Channel* channel = in.header().channels().findChannel(channels[c].name);
    ASSERT_NE(channel, nullptr) << channels[c].name;
    EXPECT_EQ(channel->type, Imf::FLOAT);
    frame.insert(channels[c].name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(back[c].data()),
                                              sizeof(float), sizeof(float) * w));
  }
  in.setFrameBuffer(frame);
  in.readPixels(window.min.y, window.max.y);
  for (std::size_t c = 0; c < channels.size(); ++c)
    for (int k = 0; k < w * h; ++k) {
      if (std::isnan(channels[c].values[k])) {
        EXPECT_TRUE(std::isnan(back[c][k]));
      } else {
        EXPECT_EQ(back[c][k], channels[c].values[k]) << channels[c].name << " " << k;
      }
    }
}

TEST_F(IoImage, PngReadsBackEveryByte) {
  constexpr int w = 9, h = 4;
  std::vector<std::uint8_t> rgb(w * h * 3);
  for (std::size_t k = 0; k < rgb.size(); ++k)
    rgb[k] = static_cast<std::uint8_t>((k * 37) % 256);
  const std::string path = (dir / "image.png").string();
  writePng(path, w, h, rgb);
  EXPECT_EQ(listing(), "image.png");

  const testing::DecodedPng back = testing::readPng(path);
  ASSERT_TRUE(back.ok) << back.message;
  EXPECT_EQ(back.width, static_cast<unsigned>(w));
  EXPECT_EQ(back.height, static_cast<unsigned>(h));
  EXPECT_EQ(back.rgb, rgb);
}

TEST_F(IoImage, FailedWritesLeaveNoFile) {
  const std::vector<ImageChannel> channels = {{"E", pattern(2, 2, 0)}};
  const std::vector<std::uint8_t> rgb(2 * 2 * 3, 7);
  const std::string missing = (dir / "no" / "such" / "dir" / "a").string();
  EXPECT_THROW(writeExr(missing + ".exr", 2, 2, channels), InputError);
  EXPECT_THROW(writePng(missing + ".png", 2, 2, rgb), InputError);
  // A destination that is a directory: refused, nothing created beside it.
  fs::create_directory(dir / "taken.png");
  fs::create_directory(dir / "taken.exr");
  EXPECT_THROW(writeExr((dir / "taken.exr").string(), 2, 2, channels), InputError);
  EXPECT_THROW(writePng((dir / "taken.png").string(), 2, 2, rgb), InputError);
  EXPECT_EQ(listing(), "taken.exr taken.png");
}

TEST_F(IoImage, ReplacesAnEarlierFileLeavingNoTemporary) {
  const std::string path = (dir / "a.png").string();
  writePng(path, 1, 1, std::vector<std::uint8_t>{1, 2, 3});
  writePng(path, 2, 1, std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6});
  EXPECT_EQ(listing(), "a.png");
}

double luma(const Rgb8& c) {
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

TEST(ColourMap, ViridisEndsAndRisesInLightness) {
  EXPECT_EQ(falseColour(0), (Rgb8{68, 1, 84}));
  EXPECT_EQ(falseColour(1), (Rgb8{253, 231, 37}));
  EXPECT_EQ(falseColour(-3), falseColour(0));
  EXPECT_EQ(falseColour(7), falseColour(1));
  EXPECT_EQ(falseColour(std::nan("")), kOutsideGrey);
  double previous = -1;
  for (int k = 0; k <= 256; ++k) {
    const double l = luma(falseColour(k / 256.0));
    EXPECT_GE(l, previous - 0.5) << k;  // rounding to bytes may dip by half a level
    previous = l;
  }
  EXPECT_GT(luma(falseColour(1)), luma(falseColour(0)) + 150);
}

TEST(ColourMap, DivergingWhiteAtZeroRedOverBlueUnderSaturating) {
  EXPECT_EQ(divergingColour(0), (Rgb8{255, 255, 255}));
  EXPECT_EQ(divergingColour(0.1), (Rgb8{178, 24, 43}));
  EXPECT_EQ(divergingColour(-0.1), (Rgb8{33, 102, 172}));
  EXPECT_EQ(divergingColour(5), divergingColour(0.1));
  EXPECT_EQ(divergingColour(-5), divergingColour(-0.1));
  EXPECT_EQ(divergingColour(0.5, 1.0), divergingColour(0.05));
  EXPECT_EQ(divergingColour(std::nan("")), kOutsideGrey);
  const Rgb8 over = divergingColour(0.03), under = divergingColour(-0.03);
  EXPECT_GT(over[0], over[2]);
  EXPECT_GT(under[2], under[0]);
  // Farther from 0, darker.
  EXPECT_LT(luma(divergingColour(0.08)), luma(divergingColour(0.02)));
  EXPECT_LT(luma(divergingColour(-0.08)), luma(divergingColour(-0.02)));
}

}  // namespace
}  // namespace isolux
