#pragma once
// Internal: typed, checked access to the members of a JSON object for the data-file readers
// (presets, field geometries, grid potentials). Every failure throws JsonFieldError whose text is
// "<path>: <cause>", the path a key path such as "kicks[2].speed" (the caller prefixes the file),
// so that a type error names its place instead of nlohmann's "[json.exception.type_error.302]".

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "kicklab/base/input_file.h"
#include "kicklab/base/result.h"

namespace kicklab::config::json_fields {

struct JsonFieldError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// "turn" + "particles" → "turn.particles"; "" + "t0" → "t0".
inline std::string keyPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

[[noreturn]] inline void fail(const std::string& path, const std::string& cause) {
  throw JsonFieldError(path + ": " + cause);
}

/// The value as JSON text for messages, cut to 40 characters.
inline std::string shown(const nlohmann::json& v) {
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

/// A finite number (JSON cannot write NaN or infinity; an overflowing literal is a parse error).
inline double number(const nlohmann::json& v, const std::string& path) {
  if (!v.is_number()) fail(path, "not a number (" + shown(v) + ")");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(path, "not a finite number (" + shown(v) + ")");
  return d;
}

/// An integer that fits an int; 1e3 counts (an integral value), 2.5 or 1e10 do not.
inline int integer(const nlohmann::json& v, const std::string& path) {
  const double d = number(v, path);
  constexpr double kMin = std::numeric_limits<int>::min(), kMax = std::numeric_limits<int>::max();
  if (d != std::floor(d) || d < kMin || d > kMax) {
    fail(path, "not an integer in [" + std::to_string(std::numeric_limits<int>::min()) + ", " +
                   std::to_string(std::numeric_limits<int>::max()) + "] (" + shown(v) + ")");
  }
  if (v.is_number_integer()) return static_cast<int>(v.get<std::int64_t>());
  return static_cast<int>(d);
}

inline std::string string(const nlohmann::json& v, const std::string& path) {
  if (!v.is_string()) fail(path, "not a string (" + shown(v) + ")");
  return v.get<std::string>();
}

/// Member `key` of `obj` read by `read`, or `fallback` when absent.
template <typename T, typename Read>
T optional(const nlohmann::json& obj, const char* key, const std::string& parent, T fallback,
           Read read) {
  const auto it = obj.find(key);
  return it == obj.end() ? fallback : read(*it, keyPath(parent, key));
}

/// Member `key` of `obj` read by `read`; a missing key is an error.
template <typename Read>
auto required(const nlohmann::json& obj, const char* key, const std::string& parent, Read read) {
  const auto it = obj.find(key);
  if (it == obj.end()) fail(keyPath(parent, key), "missing");
  return read(*it, keyPath(parent, key));
}

/// The whole file, a regular file of at most base::kConfigFileLimit bytes (core/input_file.h:
/// a named pipe or a device is refused without blocking); error "PATH: cannot open file", ...
inline base::Result<std::string> readText(const std::filesystem::path& path,
                                          std::string_view what = "settings file") {
  return base::readInputFile(path, base::kConfigFileLimit, what);
}

/// An editor on Windows may begin a file with a UTF-8 byte order mark; it is not content.
inline std::string withoutBom(const std::string& text) {
  return text.starts_with("\xEF\xBB\xBF") ? text.substr(3) : text;
}

/// Error text when `obj` has a key outside `known` (a misspelled key must not be ignored), else "".
inline std::string unknownKey(const nlohmann::json& obj, std::initializer_list<const char*> known,
                              const std::string& where) {
  for (const auto& [key, value] : obj.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      return where + ": unknown key '" + key + "' (known: " + list + ")";
    }
  }
  return {};
}

}  // namespace kicklab::config::json_fields
