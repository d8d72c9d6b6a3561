// kicklab_logindex LOG: maps and indexes a game.log (no payload decode) and prints frames,
// entries and problems; used by index_vs_cat.sh to time indexing against `cat`.

#include <iostream>

#include "kicklab/log/log_reader.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: kicklab_logindex LOG\n";
    return 2;
  }
  const auto reader = kicklab::log::LogReader::open(argv[1]);
  if (!reader) {
    std::cerr << "kicklab_logindex: " << reader.error() << "\n";
    return 1;
  }
  const auto& index = reader->index();
  std::cout << reader->file() << ": " << index.frames().size() << " frames, " << index.entryCount()
            << " entries, " << index.problems().size() << " problems\n";
  return index.problems().empty() ? 0 : 1;
}
