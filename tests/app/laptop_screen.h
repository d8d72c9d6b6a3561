#pragma once
// The screen size the laptop tests run at (laptop_main.cpp's --screen), e.g. "1366x768".
#include <string>

namespace kicklab::app::test {

inline std::string& laptopScreenSize() {
  static std::string size = "1366x768";
  return size;
}

}  // namespace kicklab::app::test
