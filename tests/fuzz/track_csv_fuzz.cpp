// Fuzz target: platoon-track's side files, read as runTrack (io/track_run.cpp) reads them: the
// same bytes as a timestamps CSV (frame, t) and as a ground-truth CSV (frame, range_m,
// bearing_rad [, visible]), through CsvTable and its cell parsers.

#include <cstddef>
#include <cstdint>
#include <map>

#include "memory_file.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/io/csv_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static platoon::fuzz::MemoryFile file;
  const std::string& path = file.assign(data, size);
  try {
    const platoon::CsvTable table(path, {"frame", "t"});
    std::map<std::size_t, double> stamps;
    for (const auto& r : table.rows()) stamps[r.integer("frame")] = r.number("t");
  } catch (const platoon::ConfigError&) {
  }
  try {
    const platoon::CsvTable table(path, {"frame", "range_m", "bearing_rad"});
    struct Truth {
      double range, bearing;
      bool visible;
    };
    std::map<std::size_t, Truth> truth;
    for (const auto& r : table.rows())
      truth[r.integer("frame")] =
          Truth{r.number("range_m"), r.number("bearing_rad"), !r.has("visible") || r.number("visible") != 0.0};
  } catch (const platoon::ConfigError&) {
  }
  return 0;
}
