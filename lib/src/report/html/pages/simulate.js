// simulate: one closed-loop run or several overlaid (frictune report A.json B.json ...),
// as the paper's Figures 4-11. Reads the simulate JSON of each run: controller, metrics,
// units, config.plant.payload and trajectory {t, x_d, x, e, current, u_hat, ...}.
"use strict";

FrictuneReport.page("simulate", (runs) => {
  const payload = (run) => run.config.plant.payload;
  const sameController = runs.every((run) => run.controller === runs[0].controller);
  const samePayload = runs.every((run) => payload(run) === payload(runs[0]));
  const label = (run) => sameController && !samePayload ? payload(run) + " kg"
                         : !sameController && samePayload ? run.controller.toUpperCase()
                         : run.controller.toUpperCase() + ", " + payload(run) + " kg";
  const time = { label: "t [s]" };
  const chart = (title, yLabel, column) => ({
    title, x: time, y: { label: yLabel },
    series: runs.map((run, i) => ({ label: label(run), x: run.trajectory.t, y: run.trajectory[column],
                                    color: FrictuneReport.color(i) })),
  });
  const tracking = chart("Position tracking", "angle [rad]", "x");
  tracking.series.unshift({ label: "x_d", x: runs[0].trajectory.t, y: runs[0].trajectory.x_d,
                            color: "#000", dash: [6, 4] });
  const metricNames = ["convergence_time", "iae", "ise", "itae", "steady_rms_error",
                       "max_abs_current", "chattering", "final_uncertainty_estimate"];
  const failed = runs.filter((run) => run.metrics.convergence_time === null);
  const first = runs[0];
  const what = sameController ? first.controller.toUpperCase() : runs.map(label).join(" vs ");
  const where = samePayload ? ", " + payload(first) + " kg payload" : "";
  return {
    title: "frictune simulate: " + what + where,
    headline: runs.length === 1
      ? [{ label: "convergence time", value: first.metrics.convergence_time, unit: "s" },
         { label: "IAE", value: first.metrics.iae, unit: "rad*s" },
         { label: "max |current|", value: first.metrics.max_abs_current, unit: "A" },
         { label: "chattering", value: first.metrics.chattering, unit: "A/s" }]
      : [{ label: "runs", value: runs.length },
         { label: "lowest IAE", value: Math.min(...runs.map((r) => r.metrics.iae)), unit: "rad*s" }],
    verdict: failed.length
      ? { text: failed.map(label).join(", ") + ": error never settles within " +
                failed[0].metrics.tolerance + " rad", level: "bad" }
      : { text: "every run settles within " + first.metrics.tolerance + " rad", level: "ok" },
    sections: [
      { title: "Tracking", note: "Drag to zoom, double-click to reset, click a legend entry to hide it.",
        charts: [tracking, chart("Tracking error e = x - x_d", "e [rad]", "e")] },
      { title: "Control", charts: [chart("Control input: motor current", "current [A]", "current"),
                                   chart("Uncertainty bound estimate U-hat", "U-hat [rad/s^2]", "u_hat")] },
      { title: "Metrics", tables: [{
          columns: ["metric", "unit", ...runs.map(label)],
          rows: metricNames.map((name) => [name, first.units[name], ...runs.map((r) => r.metrics[name])]),
        }] },
    ],
  };
});
