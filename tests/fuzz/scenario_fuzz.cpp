// Fuzz target: a scenario file through the parser and its validation (io/formats/scenario.hpp), with
// --set overrides: each input line "#set KEY=VALUE" (a YAML comment, so the text parses the same
// without it) is also passed as an override, as platoon-sim --set does.
// A bad scenario must come out as a ConfigError; any other exception escapes to libFuzzer.
// The text is read as a file in data/scenarios/ (relative camera and texture paths resolve there).

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("#set ", 0) == 0) overrides.push_back(line.substr(5));
  try {
    platoon::parseScenario(text, PLATOON_SCENARIO_SOURCE, overrides);
  } catch (const platoon::ConfigError&) {
  }
  return 0;
}
