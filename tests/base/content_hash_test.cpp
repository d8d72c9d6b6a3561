// contentHash of bytes in memory is contentHash of the file holding them (import hashes the
// mapped log, the media locator hashes the file on another machine), across the file reader's
// 1 MiB chunks.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "kicklab/base/content_hash.h"

namespace kicklab {
namespace {

namespace fs = std::filesystem;

TEST(ContentHash, BytesInMemoryHashAsTheFileHoldingThem) {
  const fs::path dir = fs::temp_directory_path() / ("hash-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string bytes;
  std::uint32_t x = 12345;
  for (const std::size_t size : {0u, 1u, 1048575u, 1048576u, 1048577u, 3145735u}) {
    while (bytes.size() < size) {
      x = x * 1664525u + 1013904223u;  // any bytes, every value
      bytes += static_cast<char>(x >> 24);
    }
    const std::string data = bytes.substr(0, size);
    const fs::path file = dir / ("f" + std::to_string(size));
    std::ofstream(file, std::ios::binary) << data;
    const auto fromFile = base::contentHash(file);
    ASSERT_TRUE(fromFile) << fromFile.error();
    EXPECT_EQ(fromFile->size(), 32u);
    EXPECT_EQ(base::contentHash(std::string_view(data)), *fromFile) << size << " bytes";
    if (size > 0) {
      std::string changed = data;
      changed[size / 2] ^= 1;
      EXPECT_NE(base::contentHash(std::string_view(changed)), *fromFile) << size << " bytes";
    }
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace kicklab
