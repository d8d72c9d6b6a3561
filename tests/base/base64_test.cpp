// base64 against the test vectors of RFC 4648, section 10, and bytes of every value.

#include <gtest/gtest.h>

#include <string>

#include "kicklab/base/base64.h"

namespace kicklab {
namespace {

TEST(Base64, Rfc4648TestVectors) {
  EXPECT_EQ(base::base64(""), "");
  EXPECT_EQ(base::base64("f"), "Zg==");
  EXPECT_EQ(base::base64("fo"), "Zm8=");
  EXPECT_EQ(base::base64("foo"), "Zm9v");
  EXPECT_EQ(base::base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base::base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base::base64("foobar"), "Zm9vYmFy");
}

TEST(Base64, HighBytesAndThePngSignature) {
  EXPECT_EQ(base::base64(std::string("\xff\xff\xff", 3)), "////");
  EXPECT_EQ(base::base64(std::string("\xfb\xef\xbe", 3)), "++++");
  EXPECT_EQ(base::base64(std::string("\0\0\0", 3)), "AAAA");
  // Every PNG begins 89 50 4E 47 0D 0A 1A 0A: "iVBORw0KGgo" in a data: URI.
  EXPECT_EQ(base::base64("\x89PNG\r\n\x1a\n"), "iVBORw0KGgo=");
}

}  // namespace
}  // namespace kicklab
