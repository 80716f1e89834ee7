#include "frictune/report/fit_table.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace frictune {
namespace {

// "ceres (CONVERGENCE: ..., 7 iterations, 40 evaluations, J_e 0.5 -> 0.0182, 0.4 ms)"
std::string FormatStage(const FitStage& stage) {
  std::ostringstream out;
  out << stage.method << ": " << stage.termination;
  if (!stage.message.empty()) out << " (" << stage.message << ")";
  out << "; ";
  if (stage.iterations > 0) out << stage.iterations << " iterations, ";
  out << stage.evaluations << " evaluations";
  if (std::isfinite(stage.final_cost)) {
    out << ", " << stage.objective << ' ';
    if (std::isfinite(stage.initial_cost)) out << stage.initial_cost << " -> ";
    out << stage.final_cost;
  }
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, ", %.3g s", stage.seconds);
  return out.str() + seconds;
}

}  // namespace

std::string FormatFitTable(const Fit& fit, double mean_abs_torque) {
  std::ostringstream out;
  char line[200];
  const bool uncertain = fit.uncertainty.has_value();
  out << "model: " << fit.model.Description() << "\n\n";
  std::snprintf(line, sizeof line, "%-13s %14s  %-16s %12s %12s", "parameter", "value", "unit",
                "lower", "upper");
  out << line;
  if (uncertain) {
    std::snprintf(line, sizeof line, " %11s  %s", "std error", "95 % interval");
    out << line;
  }
  out << '\n';
  std::vector<std::string> poorly_identified, notes;
  for (int i = 0; i < fit.layout.size(); ++i) {
    const char* name = fit.layout[i].name.c_str();
    const char* unit = fit.layout[i].unit.c_str();
    if (!fit.identified[i]) {
      std::snprintf(line, sizeof line, "%-13s %14s  %-16s\n", name, "(no data)", unit);
      out << line;
      continue;
    }
    std::snprintf(line, sizeof line, "%-13s %14.6g  %-16s %12.4g %12.4g", name, fit.params[i],
                  unit, fit.bounds.lower[i], fit.bounds.upper[i]);
    out << line;
    if (uncertain) {
      const ParameterUncertainty& u = fit.uncertainty->parameters[i];
      if (u.well_identified) {
        std::snprintf(line, sizeof line, " %11.3g  [%.6g, %.6g]%s", u.standard_error, u.lower,
                      u.upper, u.note.empty() ? "" : " (note below)");
        if (!u.note.empty()) notes.push_back(std::string(name) + ": " + u.note);
      } else {
        std::snprintf(line, sizeof line, " %11s  poorly identified (below)", "-");
        poorly_identified.push_back(std::string(name) + ": " + u.reason);
      }
      out << line;
    }
    out << '\n';
  }
  for (const auto& reason : poorly_identified) out << "poorly identified: " << reason << '\n';
  for (const auto& note : notes) out << "note: " << note << '\n';
  out << '\n';
  std::snprintf(line, sizeof line, "%-22s %.6g N^2*m^2\n", "J_e (eq. 29)", fit.cost);
  out << line;
  const double share = mean_abs_torque > 0.0 ? 100.0 * fit.rms / mean_abs_torque : 0.0;
  std::snprintf(line, sizeof line, "%-22s %.6g N*m (%.2f %% of mean |torque|)\n", "RMS residual",
                fit.rms, share);
  out << line;
  if (uncertain) {
    std::snprintf(line, sizeof line, "%-22s s^2 = %.4g N^2*m^2, %d degrees of freedom, t = %.4g\n",
                  "residual variance", fit.uncertainty->residual_variance,
                  fit.uncertainty->degrees_of_freedom, fit.uncertainty->t_quantile);
    out << line;
  }
  std::snprintf(line, sizeof line, "%-22s %lld\n", "evaluations",
                static_cast<long long>(fit.evaluations));
  out << line;
  std::snprintf(line, sizeof line, "%-22s %.3g s\n", "wall time", fit.seconds);
  out << line;
  std::snprintf(line, sizeof line, "%-22s %s\n", "termination", fit.termination.c_str());
  out << line;
  if (fit.stages.size() > 1 || (fit.stages.size() == 1 && fit.stages[0].method != "ga")) {
    for (const auto& stage : fit.stages) out << "stage " << FormatStage(stage) << '\n';
  }
  for (const auto& note : fit.notes) out << "note: " << note << '\n';
  return out.str();
}

}  // namespace frictune
