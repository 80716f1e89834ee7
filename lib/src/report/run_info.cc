#include "frictune/report/run_info.h"

#include <ctime>

namespace frictune {

const char* FrictuneVersion() { return FRICTUNE_VERSION; }

void StampRun(const std::string& kind, const std::string& command_line,
              const std::string& input, nlohmann::json* result) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  (*result)["kind"] = kind;
  (*result)["run"] = {{"command", command_line},
                      {"input", input},
                      {"version", FrictuneVersion()},
                      {"date", date}};
}

}  // namespace frictune
