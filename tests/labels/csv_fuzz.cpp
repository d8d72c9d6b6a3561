// libFuzzer target: any bytes as a label CSV file must import into a fresh in-memory database or
// give one error, without a crash, hang, leak or UB (issue 14); every row that passes its checks
// is written (games, robot logs, events, annotations) before a later row may fail.
// Seeds: tests/fuzz-seeds/kicklab_labels_csv_fuzz.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "kicklab/db/database.h"
#include "kicklab/labels/io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kicklab;
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto db = db::Database::open(":memory:");
  if (!db) std::abort();
  labels::LabelImportOptions options;
  options.replace = size % 2 == 0;
  (void)labels::importLabelsText(*db, text, "fuzz/labels.csv", options);
  return 0;
}
