#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "command.h"
#include "frictune/data/csv_reader.h"
#include "frictune/diagnose/diagnosis.h"
#include "frictune/diagnose/diagnosis_json.h"
#include "frictune/report/curves_json.h"
#include "frictune/report/output_file.h"
#include "model_option.h"

namespace frictune::cli {
namespace {

struct DiagnoseSettings {
  std::string data_path;
  Drive drive;
  std::string model = "base";
  bool automatic = false;
  std::string json_path;
  std::string report_path;
  bool quiet = false;
  DiagnoseOptions options;
};

std::string Num(double value, const char* format = "%.4g") {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

void PrintScore(const char* label, const ModelScore& score) {
  std::cout << label << score.fit.model.Description() << ": RMS " << Num(score.rms) << " N*m, held-out "
            << Num(score.held_out_rms) << " N*m, BIC " << Num(score.bic, "%.1f") << " (" << score.method
            << ", " << score.parameters << " parameters)\n";
}

void PrintDiagnosis(const Diagnosis& d) {
  PrintScore("The fit: ", d.current);
  const auto& signals = d.structure.signals;
  std::cout << "\nWhere it fails (" << signals.size()
            << (signals.size() == 1 ? " test, at p < " : " tests, each at p < ")
            << Num(d.structure.alpha_per_test, "%.2g") << "):\n";
  if (!d.structure.Any()) std::cout << "  nowhere: no test finds structure in the residuals\n";
  for (const SignalStructure& s : signals) {
    if (s.significant) std::cout << "  " << s.where << "  [" << s.test << ", p = " << Num(s.p_value, "%.2g") << "]\n";
  }
  std::cout << "\nCandidates, best held-out RMS first (" << d.folds_scheme << "):\n";
  std::printf("  %-20s %10s %10s %9s %9s  %s\n", "effect", "RMS", "held-out", "dBIC", "dAICc", "verdict");
  std::cout << std::flush;
  for (const CandidateResult& c : d.candidates) {
    std::printf("  %-20s %10.4g %10.4g %+9.1f %+9.1f  %s%s\n", c.name.c_str(), c.score.rms, c.score.held_out_rms,
                c.delta_bic, c.delta_aicc, c.qualifies ? "qualifies: " : "", c.verdict.c_str());
  }
  std::cout << std::flush;
  for (const std::string& s : d.skipped) std::cout << "  not tried: " << s << '\n';
  for (const std::string& n : d.notes) std::cout << "  note: " << n << '\n';

  std::cout << "\nVerdict: ";
  if (d.missing_effect) {
    std::cout << "missing effect " << *d.missing_effect << "\n";
    const double fall = 1.0 - d.rms_after / d.current.rms;
    std::cout << "  RMS " << Num(d.current.rms) << " -> " << Num(d.rms_after) << " N*m (" << Num(-100.0 * fall, "%+.1f")
              << " %), held-out " << Num(d.current.held_out_rms) << " -> " << Num(d.held_out_rms_after) << " N*m\n";
    for (const Diagnosis::RegionError& r : d.failing_regions) {
      std::cout << "  where it failed: " << r.where << ": RMS " << Num(r.rms_before) << " -> " << Num(r.rms_after)
                << " N*m (" << r.rows << " rows)\n";
    }
    for (const CandidateResult& c : d.candidates) {
      if (c.name != *d.missing_effect) continue;
      const std::vector<std::string> old_names = d.current.fit.model.ParameterNames();
      for (int i = 0; i < c.score.fit.layout.size(); ++i) {
        const ParameterSpec& spec = c.score.fit.layout[i];
        if (std::find(old_names.begin(), old_names.end(), spec.name) != old_names.end()) continue;
        const ParameterUncertainty& u = c.score.fit.uncertainty->parameters[i];
        std::cout << "  " << spec.name << " = " << Num(c.score.fit.params[i], "%.5g") << " " << spec.unit;
        if (u.well_identified) std::cout << "  95 % [" << Num(u.lower, "%.5g") << ", " << Num(u.upper, "%.5g") << "]";
        if (!u.note.empty()) std::cout << "  (" << u.note << ")";
        std::cout << '\n';
      }
    }
  } else if (!d.indistinguishable.empty()) {
    std::cout << "nothing named: the data cannot tell these apart:";
    for (std::size_t k = 0; k < d.indistinguishable.size(); ++k) {
      std::cout << (k == 0 ? " " : "; ") << d.indistinguishable[k];
    }
    std::cout << '\n';
  } else {
    std::cout << "no effect of the library is missing (missing_effect null)\n";
  }
  if (!d.unexplained.empty()) {
    std::cout << "  structure no effect of the library explains (a poor fit):\n";
    for (const std::string& w : d.unexplained) std::cout << "    " << w << '\n';
  } else if (d.remaining_structure) {
    std::cout << "  structure remains:\n";
    for (const std::string& w : d.structure_after.Where()) std::cout << "    " << w << '\n';
  } else {
    std::cout << "  no structure remains in the residuals\n";
  }
}

int RunDiagnose(const DiagnoseSettings& settings) {
  std::vector<std::string> warnings;
  const Measurements data = ReadMeasurementsCsv(settings.data_path, settings.drive, &warnings);
  PrintWarnings(warnings);
  const FrictionModel model = ParseModel(settings.model);
  std::cout << "frictune diagnose: " << data.source << " (" << data.size() << " rows: " << data.CountPositive()
            << " positive, " << data.CountNegative() << " negative speeds)\n";
  Progress progress(!settings.quiet);
  nlohmann::json json;
  if (settings.automatic) {
    int index = 0;
    progress.Update("diagnose step 1: " + model.Description());
    const std::vector<Diagnosis> steps =
        DiagnoseUntilComplete(data, model, settings.options, [&](const Diagnosis& d) {
          progress.Update("");
          std::cout << "\n== step " << ++index << ": " << d.current.fit.model.Description() << " ==\n";
          PrintDiagnosis(d);
          if (d.missing_effect) progress.Update("diagnose step " + std::to_string(index + 1) + ": " +
                                                d.model_after.Description());
        });
    std::cout << "\nauto: " << steps.front().current.fit.model.Description() << " -> "
              << steps.back().model_after.Description() << ", RMS " << Num(steps.front().current.rms) << " -> "
              << Num(steps.back().rms_after) << " N*m"
              << (steps.back().remaining_structure ? "; structure remains" : "; no structure remains") << '\n';
    // The report shows the first step: where the model first fails and what was found.
    json = DiagnosisStepsToJson(steps);
    AddDiagnosisCurves(steps.front(), data, &json);
  } else {
    progress.Update("diagnose: fitting " + model.Description() + " and every candidate");
    const Diagnosis d = Diagnose(data, model, settings.options);
    progress.Update("");
    std::cout << '\n';
    PrintDiagnosis(d);
    json = DiagnosisToJson(d);
    AddDiagnosisCurves(d, data, &json);
  }
  json["seed"] = settings.options.structure.seed;
  WriteResult("diagnose", data.source, json, settings.json_path, settings.report_path);
  return 0;
}

}  // namespace

void AddDiagnoseCommand(CLI::App& app, Runner* runner) {
  auto settings = std::make_shared<DiagnoseSettings>();
  CLI::App* command = app.add_subcommand(
      "diagnose", "Show where a friction model fails and which physical effect is missing");
  command->footer(
      "Fits the model, tests its residuals against speed (each branch, log axis), position\n"
      "(binned and periodogram), time order, temperature, load, acceleration and every other\n"
      "column, then fits each applicable effect on top and scores it by cross-validated\n"
      "(held-out) RMS and by BIC/AICc. An effect is named missing only when it lowers BIC by\n"
      "10 or more and the held-out RMS by 1 % or more, its parameters are identified, and the\n"
      "structure it targets disappears; effects that fit equally well are reported as\n"
      "indistinguishable and nothing is named (docs/diagnosis.md).\n"
      "\nExamples:\n  frictune diagnose log.csv\n  frictune diagnose log.csv --model +position-ripple\n"
      "  frictune diagnose log.csv --auto --json diagnosis.json");
  command->add_option("DATA.csv", settings->data_path, "Measurement CSV")->required();
  AddModelOption(*command, &settings->model);
  command->add_flag("--auto", settings->automatic,
                    "Add the missing effect and diagnose again until nothing is missing");
  command->add_option("--folds", settings->options.folds, "Cross-validation folds")
      ->check(WholeNumber(2, 50))
      ->capture_default_str();
  command->add_option("--seed", settings->options.structure.seed,
                      "Seed of the position periodogram's permutation test")
      ->check(WholeNumber(0, kLargestUint64))
      ->capture_default_str();
  command->add_option("--threads", settings->options.threads,
                      "Threads, one candidate's fit each at a time (0 = all cores); never changes the result")
      ->check(WholeNumber(0, kLargestInt))
      ->capture_default_str();
  AddDriveOptions(*command, &settings->drive);
  command->add_option("--json", settings->json_path, "Also write the diagnosis as JSON to FILE")
      ->check(OutputFile());
  AddReportOption(*command, &settings->report_path);
  command->add_flag("--quiet", settings->quiet, "No progress line on stderr");
  command->callback([settings, runner] { *runner = [settings] { return RunDiagnose(*settings); }; });
}

}  // namespace frictune::cli
