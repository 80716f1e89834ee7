// compare: several methods on one sweep. Reads the compare JSON (fits: identify objects
// with cost_above_best, best: method) and what a report adds: measurements at the top and,
// in each fit, curves, cost_history and parameter_names (as on the identify page).
"use strict";

FrictuneReport.page("compare", (results) => {
  const comparison = results[0];
  const m = comparison.measurements;
  const fits = comparison.fits;
  const best = fits.find((fit) => fit.method === comparison.best);
  const close = fits.filter((fit) => fit.cost_above_best <= 0.01).length;
  const curves = fits.flatMap((fit, i) => FrictuneFit.curveSeries(fit, fit.method,
                                                                   FrictuneReport.color(i)));
  const sections = [
    { title: "Fits", note: "Every method's curve over the same " + m.speed.length + " rows.",
      charts: [FrictuneFit.torqueChart("Friction torque against speed: every method", m, curves),
               FrictuneFit.residualChart("Residual against speed, per method", m, fits)] },
  ];
  const convergence = FrictuneFit.convergenceChart(fits);
  if (convergence) sections.push({ title: "Convergence", charts: [convergence] });
  sections.push({
    title: "Ranking",
    note: "J_e above best = (J_e - J_e,best) / J_e,best; a method well above the best stopped " +
          "in a local minimum or ran out of budget.",
    tables: [{
      columns: ["method", "J_e [N^2*m^2]", "RMS [N*m]", "J_e above best", "evaluations",
                "seconds", "termination"],
      rows: [...fits].sort((a, b) => a.cost - b.cost).map((fit) => [
        fit.method, fit.cost, fit.rms,
        fit === best ? { text: "best", level: "ok" }
                     : { text: fit.cost_above_best, level: fit.cost_above_best > 0.01 ? "warn" : "" },
        fit.evaluations, fit.seconds, fit.termination]),
    }],
  });
  for (const fit of fits) {
    sections.push({ title: "Parameters: " + fit.method, tables: [FrictuneFit.parameterTable(fit)] });
  }
  return {
    title: "frictune compare: " + fits.map((fit) => fit.method).join(", "),
    headline: [
      { label: "best method", value: best.method },
      { label: "best J_e (eq. 29)", value: best.cost, unit: "N^2*m^2" },
      { label: "best RMS", value: best.rms, unit: "N*m" },
      { label: "methods", value: fits.length },
    ],
    verdict: close === fits.length ? { text: "every method within 1 % of the best J_e", level: "ok" }
             : { text: (fits.length - close) + " of " + fits.length +
                       " methods more than 1 % above the best J_e", level: "warn" },
    sections,
  };
});
