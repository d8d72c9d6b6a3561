#pragma once
// What both GameController log readers (gc_log.cpp: GC3 YAML, gc_java_log.cpp: the Java text
// log) need of dates and text. Internal to kicklab_logparsing.

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>
#include <vector>

namespace kicklab::log::gc_text {

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
inline std::int64_t daysFromCivil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

inline bool validDate(int y, int mo, int d, int h, int mi, int s) {
  return y >= 1970 && y < 3000 && mo >= 1 && mo <= 12 && d >= 1 && d <= 31 && h >= 0 && h <= 24 &&
         mi >= 0 && mi < 60 && s >= 0 && s <= 60;
}

inline double epochSeconds(int y, int mo, int d, int h, int mi, int s) {
  return static_cast<double>(daysFromCivil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d)) *
                                 86400 +
                             h * 3600 + mi * 60 + s);
}

inline std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

inline std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// An editor on Windows may begin a file with a UTF-8 byte order mark; it is not content.
inline std::string withoutBom(const std::string& text) {
  return text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text;
}

inline const std::vector<std::string>& stateNames() {
  static const std::vector<std::string> names = {"INITIAL",  "READY",   "SET",    "PLAYING",
                                                 "FINISHED", "STANDBY", "TIMEOUT"};
  return names;
}

inline bool isState(const std::string& upperName) {
  const auto& n = stateNames();
  return std::find(n.begin(), n.end(), upperName) != n.end();
}

}  // namespace kicklab::log::gc_text
