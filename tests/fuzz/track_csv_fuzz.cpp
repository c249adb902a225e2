// Fuzz target: platoon-track's side files through CsvTable, as runTrack's readers
// (io/runners/track_run.cpp, readTimestamps and readGroundTruth) take them: the same bytes as a timestamps
// CSV (frame, t) and as a ground-truth CSV (frame, range_m, bearing_rad [, visible]), rows by frame
// number (duplicates refused), each cell through its parser.

#include <cstddef>
#include <cstdint>

#include "memory_file.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/csv_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static platoon::fuzz::MemoryFile file;
  const std::string& path = file.assign(data, size);
  try {
    const platoon::CsvTable table(path, {"frame", "t"});
    for (const auto& [frame, row] : table.rowsBy("frame")) row->number("t");
  } catch (const platoon::ConfigError&) {
  }
  try {
    const platoon::CsvTable table(path, {"frame", "range_m", "bearing_rad"});
    for (const auto& [frame, row] : table.rowsBy("frame")) {
      row->number("range_m");
      row->number("bearing_rad");
      if (row->has("visible")) row->text("visible");
    }
  } catch (const platoon::ConfigError&) {
  }
  return 0;
}
