#pragma once
// Writes the text log of the Java GameController at tag RoboCup2015 (a6853f246), the program of
// the 2015 games, for a simulated half: the lines, their order and their quirks as that program
// writes them (tests/logparsing/data/java-gc/FORMAT.md, which cites the source).

#include <filesystem>
#include <string>

#include "kicklab/core/result.h"
#include "kicklab/core/sim/game.h"

namespace kicklab::demo {

struct JavaGcLogClock {
  double startTime = 0.0;  ///< true time at which the operator pressed Start (s)
  /// The GameController machine's local wall clock at Start, as seconds since 1970-01-01T00:00
  /// of that local time (the program writes no zone), with its milliseconds.
  double wallClockStart = 0.0;
};

struct JavaGcLogTeam {
  std::string name;    ///< as teams.cfg of the 2015 program names it ("Berlin United")
  std::string colour;  ///< "Red" or "Blue" (data/SPL.java @ RoboCup2015 l.26)
};

struct JavaGcLogFile {
  std::filesystem::path path;  ///< <folder>/log_yyyy-MM-dd_HH-mm-ss-S.txt, the time of Start
  /// True time of the log's time 0 as a reader counts it: the whole second of its first line.
  double zeroTime = 0.0;
};

/// Header at Start (league, game type, auto colour change, broadcast address, the team line
/// with team 0 = home, the left team of the first half); then, each at the whole second (cut
/// off, not rounded) the operator entered it: `Ready`, `Set`, `Playing`, `Finished` (no
/// `Initial`: the program writes none at Start), a goal as `Goal for <colour>` + `Ready` in one
/// second, an entered out as `Out by <colour of the team that played the ball out>` (the 2015
/// program has no set plays), an entered pushing foul as `Player Pushing <colour> <n>`. What
/// the operator missed is not in it. The program keeps running after the half: no `Shutdown`.
core::Result<JavaGcLogFile> writeJavaGcLog(const std::filesystem::path& folder,
                                           const core::sim::GameSimulator& game,
                                           const JavaGcLogClock& clock, const JavaGcLogTeam& home,
                                           const JavaGcLogTeam& away);

}  // namespace kicklab::demo
