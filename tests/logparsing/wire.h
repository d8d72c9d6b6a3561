#pragma once
// Hand-written bytes for test fixtures, straight from the format description (DESIGN.md §3) and
// the protobuf wire format; deliberately independent of LogWriter and of libprotobuf.

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace kicklab::log::wire {

inline std::string u32(std::uint32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[i] = static_cast<char>((v >> (8 * i)) & 0xff);
  return s;
}

/// One log entry: u32 frame | name '\0' | u32 size | payload.
inline std::string entry(std::uint32_t frame, std::string_view name, std::string_view payload) {
  return u32(frame) + std::string(name) + '\0' + u32(static_cast<std::uint32_t>(payload.size())) +
         std::string(payload);
}

inline std::string varint(std::uint64_t v) {
  std::string s;
  while (v >= 0x80) {
    s += static_cast<char>((v & 0x7f) | 0x80);
    v >>= 7;
  }
  s += static_cast<char>(v);
  return s;
}

inline std::string key(int field, int wireType) {
  return varint(static_cast<std::uint64_t>(field) << 3 | static_cast<std::uint64_t>(wireType));
}

/// Varint field (int32, uint32, int64, bool, enum); negative int32 as 10-byte two's complement.
inline std::string vint(int field, std::int64_t v) {
  return key(field, 0) + varint(static_cast<std::uint64_t>(v));
}

inline std::string f64(int field, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  std::string s = key(field, 1);
  for (int i = 0; i < 8; ++i) s += static_cast<char>((bits >> (8 * i)) & 0xff);
  return s;
}

/// Length-delimited field: string, bytes or embedded message.
inline std::string len(int field, std::string_view bytes) {
  return key(field, 2) + varint(bytes.size()) + std::string(bytes);
}

inline std::string frameInfo(std::uint32_t frame, std::uint32_t timeMs) {
  return vint(1, frame) + vint(2, timeMs);
}

inline std::string vec2(double x, double y) {
  return f64(1, x) + f64(2, y);
}

}  // namespace kicklab::log::wire
