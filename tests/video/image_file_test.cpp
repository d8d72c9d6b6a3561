// Writing frames as PPM and PNG: the pixels read back (PPM by hand, PNG through ffmpeg) equal
// the frame's.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "clips.h"
#include "kicklab/video/image_file.h"

namespace kicklab::video {
namespace {

using testing::crc32Hex;
using testing::ffmpegFrameHashes;
using testing::scratchDir;

VideoFrame gradient(int w, int h) {
  auto px = std::make_shared<std::vector<std::uint8_t>>(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < px->size(); ++i) (*px)[i] = static_cast<std::uint8_t>(i * 31 % 251);
  VideoFrame f;
  f.number = 0;
  f.width = w;
  f.height = h;
  f.rgb = px;
  return f;
}

TEST(ImageFile, PpmHoldsTheExactPixels) {
  const auto f = gradient(37, 21);
  const std::string path = scratchDir() + "/frame.PPM";
  ASSERT_TRUE(writeImage(f, path));
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string header = "P6\n37 21\n255\n";
  ASSERT_EQ(bytes.size(), header.size() + f.rgb->size());
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  const std::vector<std::uint8_t> pixels(bytes.begin() + static_cast<long>(header.size()),
                                         bytes.end());
  EXPECT_EQ(pixels, *f.rgb);
}

TEST(ImageFile, PngDecodesToTheExactPixels) {
  KICKLAB_REQUIRE_FFMPEG();
  const auto f = gradient(64, 30);
  const std::string path = scratchDir() + "/frame.png";
  ASSERT_TRUE(writeImage(f, path));
  const auto hashes = ffmpegFrameHashes(path);
  ASSERT_EQ(hashes.size(), 1u);
  EXPECT_EQ(hashes[0], crc32Hex(f.data(), f.rgb->size()));
}

TEST(ImageFile, BadRequestsAreErrors) {
  const auto f = gradient(8, 8);
  auto jpg = writeImage(f, scratchDir() + "/x.jpg");
  ASSERT_FALSE(jpg);
  EXPECT_NE(jpg.error().find("unknown image format"), std::string::npos);
  EXPECT_FALSE(writeImage(f, "/no/such/dir/x.ppm"));
  EXPECT_FALSE(writeImage(f, "/no/such/dir/x.png"));
  EXPECT_FALSE(writeImage(VideoFrame{}, scratchDir() + "/empty.png"));
}

}  // namespace
}  // namespace kicklab::video
