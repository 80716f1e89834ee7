// The fit JSON read back by simulate and generate, on arbitrary JSON, through its one
// entry function: it either gives a model with as many parameters as its layout, or
// throws std::invalid_argument naming the source. (The fit reader is one function so that this target follows it when it changes.)

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "frictune/friction/model_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json json = nlohmann::json::parse(data, data + size, nullptr, false);
  if (json.is_discarded()) return 0;  // not JSON: ReadJsonFile's error, not this one's
  try {
    const frictune::ParameterizedModel read = frictune::ParameterizedModelFromJson(json, "fuzz.json");
    if (static_cast<int>(read.params.size()) != read.model.ParameterCount()) std::abort();
  } catch (const std::invalid_argument& error) {
    if (std::string(error.what()).find("fuzz.json") == std::string::npos) std::abort();
  }
  return 0;
}
