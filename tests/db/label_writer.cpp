// Helper process for the crash and concurrency tests: makes label changes in a database and
// reports each one on stdout only after the call returned (i.e. after it was committed).
//
// usage: kicklab_db_label_writer DB ANNOTATOR FIRST STEP COUNT COMMENTS(0|1) [SCHEME]
// Cell c = FIRST + k*STEP (k < COUNT) is event (c mod E), label key (c div E) of the scheme
// (default "test"; its keys must include delocalized, moved, oppgoal); E = number of kick events
// of the first robot log. Cells beyond 3E wrap around and clear, then set again, so every change
// is a real one (bench/db/server_vs_file.sh on a demo game with few events).
// Output lines: "L <cell>" after the label was set, "C <cell> <k>" after comment "k<k>" was set
// on the cell's event. Exit 0 when done, 1 on any error (message on stderr).

#include <cstdio>
#include <cstdlib>
#include <string>

#include "kicklab/db/database.h"

int main(int argc, char** argv) {
  using namespace kicklab::db;
  if (argc != 7 && argc != 8) {
    std::fputs("usage: kicklab_db_label_writer DB ANNOTATOR FIRST STEP COUNT COMMENTS [SCHEME]\n",
               stderr);
    return 2;
  }
  const std::string scheme = argc == 8 ? argv[7] : "test";
  const std::string annotator = argv[2];
  const long first = std::strtol(argv[3], nullptr, 10);
  const long step = std::strtol(argv[4], nullptr, 10);
  const long count = std::strtol(argv[5], nullptr, 10);
  const bool comments = std::string(argv[6]) == "1";
  // Waits up to a minute for SQLite's write lock: with eight writers SQLite's busy handler is
  // not fair, and a writer giving up after the default 10 s would be reported (nothing lost),
  // but these tests and benchmarks are about what is stored.
  OpenOptions options;
  options.busyTimeoutMs = 60000;
  auto db = Database::open(argv[1], options);
  if (!db) {
    std::fprintf(stderr, "%s\n", db.error().c_str());
    return 1;
  }
  auto games = db->games();
  if (!games || games->empty()) return 1;
  auto logs = db->robotLogs(games->front().id);
  if (!logs || logs->empty()) return 1;
  auto events = db->kickEvents(logs->front().id);
  if (!events || events->empty()) return 1;
  const long e = static_cast<long>(events->size());
  const char* keys[] = {"delocalized", "moved", "oppgoal"};
  std::fputs("ready\n", stdout);
  std::fflush(stdout);
  for (long k = 0; k < count; ++k) {
    const long cell = first + k * step;
    const AnnotationRef ref{(*events)[static_cast<std::size_t>(cell % e)].id, annotator, scheme};
    const bool on = (cell / (3 * e)) % 2 == 0;
    if (auto s = db->setLabel(ref, keys[(cell / e) % 3], on); !s) {
      std::fprintf(stderr, "%s\n", s.error().c_str());
      return 1;
    }
    std::fprintf(stdout, "L %ld\n", cell);
    std::fflush(stdout);
    if (comments) {
      if (auto s = db->setComment(ref, "k" + std::to_string(k)); !s) {
        std::fprintf(stderr, "%s\n", s.error().c_str());
        return 1;
      }
      std::fprintf(stdout, "C %ld %ld\n", cell, k);
      std::fflush(stdout);
    }
  }
  return 0;
}
