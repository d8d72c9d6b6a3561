// libFuzzer target: any bytes as a label JSON file (the labeling tool's per-log file or merged
// archive, KickLab's older frame-number files) must import into a fresh in-memory database or
// give one error, without a crash, hang, leak or UB (issue 14). A frame-number archive creates
// its games, robot logs and events, so the database writes run too.
// Seeds: tests/fuzz-seeds/kicklab_labels_json_fuzz.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "kicklab/db/database.h"
#include "kicklab/labels/io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kicklab;
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)labels::parseIntervals(text, "fuzz/labels-fuzz.json");
  (void)labels::parseLabelArchive(text, "fuzz/archive.json");
  auto db = db::Database::open(":memory:");
  if (!db) std::abort();
  labels::LabelImportOptions options;
  options.groups.push_back({"*", "fuzz"});
  (void)labels::importLabelsText(*db, text, "fuzz/game/half1/robot/labels-fuzz.json", options);
  return 0;
}
