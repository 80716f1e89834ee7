#include "frictune/report/fit_table.h"

#include <cstdio>
#include <sstream>

namespace frictune {

std::string FormatFitTable(const Fit& fit, double mean_abs_torque) {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "%-10s %14s  %-10s %12s %12s\n", "parameter", "value", "unit",
                "lower", "upper");
  out << line;
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    const char* name = StribeckParameters::Names()[i].c_str();
    const char* unit = StribeckParameters::Units()[i].c_str();
    if (fit.identified[i]) {
      std::snprintf(line, sizeof line, "%-10s %14.6g  %-10s %12.4g %12.4g\n", name,
                    fit.params[i], unit, fit.bounds.lower[i], fit.bounds.upper[i]);
    } else {
      std::snprintf(line, sizeof line, "%-10s %14s  %-10s %12s %12s\n", name, "(no data)", unit,
                    "", "");
    }
    out << line;
  }
  out << '\n';
  std::snprintf(line, sizeof line, "%-22s %.6g N^2*m^2\n", "J_e (eq. 29)", fit.cost);
  out << line;
  const double share = mean_abs_torque > 0.0 ? 100.0 * fit.rms / mean_abs_torque : 0.0;
  std::snprintf(line, sizeof line, "%-22s %.6g N*m (%.2f %% of mean |torque|)\n", "RMS residual",
                fit.rms, share);
  out << line;
  std::snprintf(line, sizeof line, "%-22s %lld\n", "evaluations",
                static_cast<long long>(fit.evaluations));
  out << line;
  std::snprintf(line, sizeof line, "%-22s %.3f s\n", "wall time", fit.seconds);
  out << line;
  std::snprintf(line, sizeof line, "%-22s %s\n", "termination", fit.termination.c_str());
  out << line;
  for (const auto& note : fit.notes) out << "note: " << note << '\n';
  return out.str();
}

}  // namespace frictune
