// The page framework of frictune's HTML reports. A page (pages/KIND.js) is one function
// that turns the results of one command into a page spec; this file draws any spec with
// uPlot and writes what it drew into #frictune-status, which the browser tests read.
//
// Page spec:
//   { title, headline: [{label, value, unit}], verdict: {text, level: "ok"|"warn"|"bad"},
//     sections: [{title, note, charts: [chart], tables: [table]}] }
// Chart:
//   { title, x: {label, speed: bool}, y: {label, log: bool},
//     series: [{label, x: [...], y: [...], points: bool, color}], bands: [{from, to}] }
//   `speed: true` offers a linear and a symmetric log (asinh) axis, for signed speeds;
//   `points: true` draws markers only (measurements), otherwise a line; `bands` shade
//   x ranges (failing regions); `color` defaults to the palette by series position, and a
//   page that shows one thing in several charts gives it FrictuneReport.color(i) in each.
// Table: { columns: [...], rows: [[cell, ...]] }, a number cell printed to 6 digits.
"use strict";

const FrictuneReport = (() => {
  const pages = {};
  const charts = [];
  const palette = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                   "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"];
  // A line series longer than this is reduced to each pixel column's first, lowest,
  // highest and last value before drawing; tables always show the full numbers.
  const maxLinePoints = 4000;

  let errors = [];
  let drawn = 0;
  let rendered = false;

  function page(kind, build) { pages[kind] = build; }
  function color(i) { return palette[i % palette.length]; }

  // uPlot draws each chart once its layout is known, after render() returns; the status
  // is written when the last one has drawn.
  function onDraw(plot) {
    if (plot.frictuneDrawn) return;
    plot.frictuneDrawn = true;
    ++drawn;
    if (rendered && drawn === charts.length) writeStatus();
  }

  function format(value) {
    if (value === null || value === undefined) return "—";
    if (typeof value !== "number") return String(value);
    if (!isFinite(value)) return String(value);
    if (value === 0) return "0";
    const magnitude = Math.abs(value);
    if (magnitude >= 1e6 || magnitude < 1e-4) return value.toExponential(5).replace(/\.?0+e/, "e");
    return String(Number(value.toPrecision(6)));
  }

  function element(tag, className, text) {
    const node = document.createElement(tag);
    if (className) node.className = className;
    if (text !== undefined) node.textContent = text;
    return node;
  }

  // Min-max decimation into `buckets` equal x intervals; x must be ascending.
  function decimate(x, y, buckets) {
    const n = x.length;
    if (n <= maxLinePoints) return [x, y];
    const span = x[n - 1] - x[0] || 1;
    const outX = [], outY = [];
    let i = 0;
    for (let b = 0; b < buckets && i < n; ++b) {
      const end = x[0] + span * (b + 1) / buckets;
      let first = i, lo = i, hi = i;
      while (i < n && (x[i] <= end || b === buckets - 1)) {
        if (y[i] !== null && (y[lo] === null || y[i] < y[lo])) lo = i;
        if (y[i] !== null && (y[hi] === null || y[i] > y[hi])) hi = i;
        ++i;
      }
      const last = i - 1;
      for (const k of [...new Set([first, lo, hi, last])].sort((a, b) => a - b)) {
        outX.push(x[k]);
        outY.push(y[k]);
      }
    }
    return [outX, outY];
  }

  // Every series on one ascending x array, null where a series has no value.
  function align(series) {
    const tables = series.map((s) => {
      const order = s.x.map((_, i) => i).sort((a, b) => s.x[a] - s.x[b]);
      const x = order.map((i) => s.x[i]);
      const y = order.map((i) => (s.y[i] === undefined ? null : s.y[i]));
      return s.points ? [x, y] : decimate(x, y, 1000);
    });
    return uPlot.join(tables);
  }

  // Measured points as small squares, one fillRect each: uPlot's own markers (a path of
  // arcs) take seconds for 30,000 points, squares a few milliseconds.
  function drawPoints(u, spec) {
    const ctx = u.ctx;
    const side = Math.max(2, Math.round(4 * uPlot.pxRatio));
    ctx.save();
    ctx.beginPath();
    ctx.rect(u.bbox.left, u.bbox.top, u.bbox.width, u.bbox.height);
    ctx.clip();
    spec.series.forEach((s, i) => {
      if (!s.points || !u.series[i + 1].show) return;
      ctx.fillStyle = s.color || color(i);
      const xs = u.data[0], ys = u.data[i + 1];
      for (let j = 0; j < xs.length; ++j) {
        if (ys[j] === null || ys[j] === undefined) continue;
        const px = u.valToPos(xs[j], "x", true), py = u.valToPos(ys[j], "y", true);
        ctx.fillRect(px - side / 2, py - side / 2, side, side);
      }
    });
    ctx.restore();
  }

  function bandsPlugin(bands) {
    return {
      hooks: {
        drawClear: (u) => {
          const ctx = u.ctx;
          ctx.save();
          ctx.fillStyle = "rgba(214, 39, 40, 0.12)";
          for (const band of bands) {
            const left = u.valToPos(band.from, "x", true);
            const right = u.valToPos(band.to, "x", true);
            ctx.fillRect(Math.min(left, right), u.bbox.top, Math.abs(right - left), u.bbox.height);
          }
          ctx.restore();
        },
      },
    };
  }

  // A log axis passes null for its unlabelled minor ticks.
  function tickLabels(u, ticks) { return ticks.map((v) => (v === null ? "" : format(v))); }

  function chartWidth() { return Math.max(480, Math.min(1100, document.body.clientWidth - 48)); }

  function makeChart(spec, data, host, symlog) {
    const series = [{ label: spec.x.label, value: (u, v) => format(v) }];
    spec.series.forEach((s, i) => {
      const stroke = s.color || color(i);
      series.push({
        label: s.label,
        stroke,
        width: s.points ? 0 : 1.5,
        dash: s.dash,
        spanGaps: !s.points,
        paths: s.points ? () => null : undefined,
        points: { show: false },
        value: (u, v) => format(v),
      });
    });
    const xScale = symlog ? { time: false, distr: 4, asinh: spec.x.linthresh || 0.01 }
                          : { time: false };
    const yScale = spec.y.log ? { distr: 3, log: 10 } : {};
    const options = {
      title: spec.title,
      width: chartWidth(),
      height: spec.height || 320,
      scales: { x: xScale, y: yScale },
      series,
      axes: [{ label: spec.x.label, values: tickLabels },
             { label: spec.y.label, size: 70, values: tickLabels }],
      cursor: { drag: { x: true, y: true, uni: 40 } },
      legend: { live: true },
      plugins: spec.bands && spec.bands.length ? [bandsPlugin(spec.bands)] : [],
      hooks: { draw: [(u) => drawPoints(u, spec), onDraw] },
    };
    return new uPlot(options, data, host);
  }

  function renderChart(spec, parent) {
    const box = element("div", "chart");
    parent.appendChild(box);
    const data = align(spec.series);
    const host = element("div");
    let symlog = false;
    let plot = null;
    const draw = () => {
      if (plot) plot.destroy();
      plot = makeChart(spec, data, host, symlog);
      record.plot = plot;
    };
    const record = { spec, plot: null };
    if (spec.x.speed) {
      const bar = element("div", "axis-toggle", "speed axis: ");
      for (const [label, value] of [["linear", false], ["log (symmetric)", true]]) {
        const button = element("button", value === symlog ? "on" : "", label);
        button.addEventListener("click", () => {
          symlog = value;
          bar.querySelectorAll("button").forEach((b) => b.classList.toggle("on", b === button));
          draw();
        });
        bar.appendChild(button);
      }
      box.appendChild(bar);
    }
    box.appendChild(host);
    draw();
    charts.push(record);
  }

  function renderTable(table, parent) {
    const node = element("table");
    const head = element("tr");
    for (const column of table.columns) head.appendChild(element("th", "", column));
    node.appendChild(element("thead")).appendChild(head);
    const body = element("tbody");
    for (const row of table.rows) {
      const tr = element("tr");
      for (const cell of row) {
        const isObject = cell !== null && typeof cell === "object";
        const td = element("td", isObject ? cell.level || "" : typeof cell === "number" ? "num" : "",
                           format(isObject ? cell.text : cell));
        tr.appendChild(td);
      }
      body.appendChild(tr);
    }
    node.appendChild(body);
    parent.appendChild(node);
  }

  function renderHeader(run, spec, parent) {
    const header = element("header");
    header.appendChild(element("h1", "", spec.title));
    const facts = element("dl", "run");
    const fact = (label, value) => {
      if (value === undefined || value === null || value === "") return;
      facts.appendChild(element("dt", "", label));
      facts.appendChild(element("dd", "", value));
    };
    fact("command", run.command);
    fact("input", run.input);
    fact("frictune", run.version);
    fact("date", run.date);
    header.appendChild(facts);
    const headline = element("div", "headline");
    for (const item of spec.headline) {
      const box = element("div", "figure");
      box.appendChild(element("span", "label", item.label));
      box.appendChild(element("span", "value", format(item.value)));
      if (item.unit) box.appendChild(element("span", "unit", item.unit));
      headline.appendChild(box);
    }
    if (spec.verdict) {
      const box = element("div", "figure verdict " + spec.verdict.level);
      box.appendChild(element("span", "label", "verdict"));
      box.appendChild(element("span", "value", spec.verdict.text));
      headline.appendChild(box);
    }
    header.appendChild(headline);
    parent.appendChild(header);
  }

  // What the browser tests read: how many charts were drawn, how many of their series
  // hold data and how many pixels each canvas painted, errors, and the time to draw.
  function writeStatus() {
    const status = {
      charts: charts.length,
      series_with_data: charts.map((c) => c.plot.data.slice(1)
        .filter((column) => column.filter((v) => v !== null && v !== undefined).length > 1).length),
      painted_pixels: charts.map((c) => {
        const canvas = c.plot.ctx.canvas;
        const pixels = c.plot.ctx.getImageData(0, 0, canvas.width, canvas.height).data;
        let painted = 0;
        for (let i = 3; i < pixels.length; i += 4) if (pixels[i] !== 0) ++painted;
        return painted;
      }),
      errors,
      draw_ms: performance.now(),
    };
    document.getElementById("frictune-status").textContent = JSON.stringify(status);
  }

  function render(collectedErrors) {
    errors = collectedErrors;
    const results = JSON.parse(document.getElementById("frictune-results").textContent);
    const root = document.getElementById("report");
    const kind = results[0].kind;
    if (!pages[kind]) throw new Error("no page for results of kind '" + kind + "'");
    const spec = pages[kind](results);
    renderHeader(results[0].run || {}, spec, root);
    for (const section of spec.sections) {
      const node = element("section");
      node.appendChild(element("h2", "", section.title));
      if (section.note) node.appendChild(element("p", "note", section.note));
      for (const chart of section.charts || []) renderChart(chart, node);
      for (const table of section.tables || []) renderTable(table, node);
      root.appendChild(node);
    }
    window.addEventListener("resize", () => {
      for (const c of charts) c.plot.setSize({ width: chartWidth(), height: c.plot.height });
    });
    rendered = true;
    if (drawn === charts.length) writeStatus();
  }

  return { page, render, format, color };
})();
