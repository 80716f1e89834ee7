// identify: one fit. Reads the identify JSON (method, params, units, bounds, cost, rms,
// uncertainty, stages, notes, cost_history, parameter_names) and what a report adds to
// it: measurements {speed, torque, mean_abs_torque} and curves {residual, positive
// {speed, torque}, negative {speed, torque}}.
"use strict";

// Charts and tables of a fit, shared with the compare page.
const FrictuneFit = {
  // The model's curve of each branch, as two line series of one colour.
  curveSeries(fit, label, color) {
    const series = [];
    for (const [branch, name] of [["positive", "v > 0"], ["negative", "v < 0"]]) {
      const curve = fit.curves[branch];
      if (curve && curve.speed.length) {
        series.push({ label: label + ", " + name, x: curve.speed, y: curve.torque, color });
      }
    }
    return series;
  },

  measuredSeries(measurements) {
    return { label: "measured", x: measurements.speed, y: measurements.torque, points: true,
             color: "#555" };
  },

  // Measured points drawn last, over the curves.
  torqueChart(title, measurements, series) {
    return { title, x: { label: "speed [rad/s]", speed: true }, y: { label: "torque [N*m]" },
             series: [...series, FrictuneFit.measuredSeries(measurements)] };
  },

  residualChart(title, measurements, fits) {
    return {
      title, x: { label: "speed [rad/s]", speed: true }, y: { label: "residual e_I [N*m]" },
      series: fits.map((fit, i) => ({ label: fit.method, x: measurements.speed,
                                      y: fit.curves.residual, points: true,
                                      color: FrictuneReport.color(i) })),
    };
  },

  convergenceChart(fits) {
    const colored = fits.map((fit, i) => ({ fit, color: FrictuneReport.color(i) }));
    const withHistory = colored.filter(({ fit }) => fit.cost_history && fit.cost_history.length > 1);
    if (!withHistory.length) return null;
    return {
      title: "GA convergence: best J_e per generation",
      x: { label: "generation" }, y: { label: "best J_e [N^2*m^2]", log: true },
      series: withHistory.map(({ fit, color }) => ({ label: fit.method, color,
                                                     x: fit.cost_history.map((_, i) => i + 1),
                                                     y: fit.cost_history })),
    };
  },

  parameterTable(fit) {
    const uncertainty = fit.uncertainty ? fit.uncertainty.parameters : {};
    const rows = fit.parameter_names.map((name) => {
      const u = uncertainty[name];
      const interval = u && u.ci95 ? "[" + FrictuneReport.format(u.ci95[0]) + ", " +
                                     FrictuneReport.format(u.ci95[1]) + "]" : "—";
      const flag = !u ? { text: "no estimate", level: "" }
                   : !u.well_identified ? { text: u.reason, level: "warn" }
                   : u.note ? { text: "well identified; " + u.note, level: "warn" }
                            : { text: "well identified", level: "ok" };
      return [name, fit.params[name], fit.units[name], fit.bounds[name][0], fit.bounds[name][1],
              u ? u.standard_error : null, interval, flag];
    });
    return { columns: ["parameter", "value", "unit", "lower", "upper", "std error",
                       "95 % interval", "identification"], rows };
  },

  stageTable(fit) {
    return {
      columns: ["stage", "termination", "iterations", "evaluations", "seconds", "objective",
                "initial", "final"],
      rows: fit.stages.map((s) => [s.method, s.termination, s.iterations, s.evaluations,
                                   s.seconds, s.objective, s.initial_cost, s.final_cost]),
    };
  },

  poorlyIdentified(fit) {
    if (!fit.uncertainty) return [];
    return fit.parameter_names.filter((name) => !fit.uncertainty.parameters[name].well_identified);
  },
};

FrictuneReport.page("identify", (results) => {
  const fit = results[0];
  const m = fit.measurements;
  const poor = FrictuneFit.poorlyIdentified(fit);
  const verdict = !fit.uncertainty ? { text: "no uncertainty estimate", level: "warn" }
                  : poor.length ? { text: "poorly identified: " + poor.join(", "), level: "warn" }
                                : { text: "every parameter well identified", level: "ok" };
  const sections = [
    { title: "Fit", note: m.speed.length + " rows; drag to zoom, double-click to reset, click a " +
                          "legend entry to hide its series.",
      charts: [FrictuneFit.torqueChart("Friction torque against speed: measured and fitted (" +
                                       fit.method + ")", m, FrictuneFit.curveSeries(fit, "model", FrictuneReport.color(0))),
               FrictuneFit.residualChart("Residual against speed (eq. 28)", m, [fit])] },
  ];
  const convergence = FrictuneFit.convergenceChart([fit]);
  if (convergence) sections.push({ title: "Convergence", charts: [convergence] });
  sections.push({ title: "Parameters", tables: [FrictuneFit.parameterTable(fit)] });
  sections.push({ title: "Stages", note: fit.termination, tables: [FrictuneFit.stageTable(fit)] });
  if (fit.notes.length) {
    sections.push({ title: "Notes", tables: [{ columns: ["note"], rows: fit.notes.map((n) => [n]) }] });
  }
  return {
    title: "frictune identify: " + fit.method,
    headline: [
      { label: "J_e (eq. 29)", value: fit.cost, unit: "N^2*m^2" },
      { label: "RMS residual", value: fit.rms, unit: "N*m" },
      { label: "RMS / mean |torque|", value: 100 * fit.rms / m.mean_abs_torque, unit: "%" },
      { label: "rows", value: m.speed.length },
    ],
    verdict,
    sections,
  };
});
