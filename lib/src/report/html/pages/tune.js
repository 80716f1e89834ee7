// tune: automatic gain tuning. Reads the tune JSON of the contract (gains {k, k1, k2,
// gamma, delta}, objective_before, objective_after) and the fields the report needs
// (docs/report.md lists them):
//   optimizer          ga, nlopt:ALG or ga+nlopt:ALG, for the history's steps
//   gains_before       the starting gains, same keys as gains
//   objective_history  best objective after each GA generation, then each NLopt evaluation
//   scenarios          [{name, before: {metrics, trajectory}, after: {metrics, trajectory}}],
//                      metrics and trajectory as in the simulate JSON; trajectory null
//                      for a run that failed
"use strict";

FrictuneReport.page("tune", (results) => {
  const t = results[0];
  const sections = [];
  if (t.objective_history.length > 1) {
    const step = t.optimizer.startsWith("ga+") ? "GA generation, then NLopt evaluation"
               : t.optimizer.startsWith("nlopt:") ? "NLopt evaluation" : "GA generation";
    sections.push({ title: "Optimisation", charts: [{
      title: "Best tuning objective", x: { label: step },
      y: { label: "objective", log: t.objective_history.every((v) => v > 0) },
      series: [{ label: "best objective", x: t.objective_history.map((_, i) => i + 1),
                 y: t.objective_history }],
    }] });
  }
  const gainNames = Object.keys(t.gains);
  sections.push({ title: "Gains", tables: [{
    columns: ["gain", "before", "after"],
    rows: gainNames.map((g) => [g, t.gains_before[g], t.gains[g]]),
  }] });
  for (const scenario of t.scenarios) {
    const runs = ["before", "after"].filter((side) => scenario[side].trajectory);
    const chart = (title, yLabel, column) => ({
      title: scenario.name + ": " + title, x: { label: "t [s]" }, y: { label: yLabel },
      series: runs.map((side) => ({ label: side, x: scenario[side].trajectory.t,
                                    y: scenario[side].trajectory[column] })),
    });
    const metrics = Object.keys(scenario.after.metrics).filter(
      (name) => typeof scenario.after.metrics[name] === "number" || scenario.after.metrics[name] === null);
    sections.push({
      title: "Scenario " + scenario.name,
      charts: runs.length ? [chart("tracking error", "e [rad]", "e"), chart("current", "current [A]", "current")]
                          : [],
      tables: [{ columns: ["metric", "before", "after"],
                 rows: metrics.map((name) => [name, scenario.before.metrics[name],
                                              scenario.after.metrics[name]]) }],
    });
  }
  const gain = (t.objective_before - t.objective_after) / t.objective_before;
  return {
    title: "frictune tune",
    headline: [
      { label: "objective before", value: t.objective_before },
      { label: "objective after", value: t.objective_after },
      { label: "improvement", value: 100 * gain, unit: "%" },
    ],
    verdict: gain > 0 ? { text: "objective lowered by " + (100 * gain).toFixed(1) + " %", level: "ok" }
                      : { text: "no improvement over the starting gains", level: "warn" },
    sections,
  };
});
