// diagnose: where the base model fails and which effect is missing. Reads the diagnose
// JSON of the contract (base.rms, candidates [{effect, rms}] best first, missing_effect,
// remaining_structure) and the fields the report needs (docs/report.md lists them):
//   measurements     {speed, torque, SIGNAL: [...], mean_abs_torque}, one value per row
//   base             {rms, model_torque: [...], residuals: [...]}
//   best             {effect, rms, model_torque: [...], residuals: [...]}, null when
//                    nothing is missing
//   candidates[i]    also held_out_rms and ic where computed
//   failing_bins     [{signal, from, to}]: ranges of a signal where the base model fails
"use strict";

FrictuneReport.page("diagnose", (results) => {
  const d = results[0];
  const m = d.measurements;
  const signals = Object.keys(m).filter((name) => Array.isArray(m[name]) && name !== "torque");
  const residualChart = (signal) => ({
    title: "Residual against " + signal,
    x: { label: signal, speed: signal === "speed" }, y: { label: "residual [N*m]" },
    bands: (d.failing_bins || []).filter((r) => r.signal === signal),
    series: [{ label: "base model", x: m[signal], y: d.base.residuals, points: true },
             ...(d.best ? [{ label: "with " + d.best.effect, x: m[signal], y: d.best.residuals,
                             points: true }] : [])],
  });
  const fit = {
    title: "Fit before and after the chosen effect",
    x: { label: "speed [rad/s]", speed: true }, y: { label: "torque [N*m]" },
    series: [{ label: "measured", x: m.speed, y: m.torque, points: true, color: "#555" },
             { label: "base model", x: m.speed, y: d.base.model_torque, points: true },
             ...(d.best ? [{ label: "with " + d.best.effect, x: m.speed, y: d.best.model_torque,
                             points: true }] : [])],
  };
  const verdict = !d.missing_effect
    ? { text: "no missing effect", level: d.remaining_structure ? "warn" : "ok" }
    : { text: "missing: " + d.missing_effect +
              (d.remaining_structure ? "; structure remains after it" : ""),
        level: d.remaining_structure ? "bad" : "warn" };
  return {
    title: "frictune diagnose",
    headline: [
      { label: "base RMS", value: d.base.rms, unit: "N*m" },
      ...(d.best ? [{ label: "RMS with " + d.best.effect, value: d.best.rms, unit: "N*m" }] : []),
      { label: "candidates", value: d.candidates.length },
    ],
    verdict,
    sections: [
      { title: "Where the model fails", note: "Shaded: the failing regions.",
        charts: signals.map(residualChart) },
      { title: "Candidate effects", note: "Best first.",
        tables: [{
          columns: ["effect", "RMS [N*m]", "held-out RMS [N*m]", "IC", "RMS change vs base"],
          rows: d.candidates.map((c) => [
            c.effect === d.missing_effect ? { text: c.effect, level: "ok" } : c.effect,
            c.rms, c.held_out_rms, c.ic,
            (100 * (c.rms - d.base.rms) / d.base.rms).toFixed(1) + " %"]),
        }] },
      { title: "Fit", charts: [fit] },
    ],
  };
});
