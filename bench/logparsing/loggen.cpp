// kicklab_loggen OUT FRAMES [FILLER_BYTES]: writes a synthetic game.log (see synthetic_game.h)
// for benchmarks such as index_vs_cat.sh.

#include <cstdlib>
#include <iostream>

#include "synthetic_game.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: kicklab_loggen OUT FRAMES [FILLER_BYTES=3000]\n";
    return 2;
  }
  const auto frames = static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 10));
  const auto filler =
      static_cast<std::uint32_t>(argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 3000);
  auto out = kicklab::log::LogWriter::create(argv[1]);
  if (!out) {
    std::cerr << "kicklab_loggen: " << out.error() << "\n";
    return 1;
  }
  if (auto s = kicklab::log::bench::writeSyntheticGame(*out, frames, filler); !s) {
    std::cerr << "kicklab_loggen: " << s.error() << "\n";
    return 1;
  }
  if (auto s = out->close(); !s) {
    std::cerr << "kicklab_loggen: " << s.error() << "\n";
    return 1;
  }
  std::cout << argv[1] << ": " << frames << " frames, " << out->bytesWritten() << " bytes\n";
  return 0;
}
