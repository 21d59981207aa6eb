// The hotbed dashboard: the job list, one job live, and a sweep side by side. Everything comes
// from the server's /api (dashboard_server.h); live updates from each job's event stream
// (Server-Sent Events), which the browser resumes after a dropped connection from the last
// event it has (Last-Event-ID), so the curves have no gap. Charts: uPlot.
"use strict";

const view = document.getElementById("view");
let me = null;             // {identity, alarm_threshold, tokens}
let cleanup = [];          // what the current view must close when it is left

const TERMINAL = new Set(["JOB_STATE_SUCCEEDED", "JOB_STATE_FAILED", "JOB_STATE_CANCELLED"]);
const COLORS = ["#1f6feb", "#d4380d", "#1a7f37", "#8250df", "#bf8700", "#0a7ea4", "#cf222e", "#57606a"];

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v; else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}
const stateName = (s) => (s || "").replace("JOB_STATE_", "");
const num = (v) => (v === undefined || v === null ? NaN : Number(v));
function duration(s) {
  if (!(s > 0)) return "—";
  const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), sec = Math.round(s % 60);
  return h ? `${h} h ${m} min` : m ? `${m} min ${sec} s` : `${sec} s`;
}

async function api(path, options) {
  const r = await fetch(path, Object.assign({credentials: "same-origin"}, options));
  if (r.status === 401) { showLogin(); throw new Error("unauthorized"); }
  if (!r.ok) throw new Error((await r.json().catch(() => ({}))).error || r.statusText);
  return r.json();
}

function leave() { for (const f of cleanup) f(); cleanup = []; view.replaceChildren(); }

// ---- login -----------------------------------------------------------------------------------
function showLogin(message) {
  leave();
  document.getElementById("who").textContent = "";
  document.getElementById("logout").hidden = true;
  const input = el("input", {type: "password", id: "token", placeholder: "your hotbed token",
                             autocomplete: "current-password"});
  const error = el("p", {class: "error", id: "login-error"}, message || "");
  const form = el("form", {class: "card login", id: "login"},
    el("h1", {}, "Log in"), el("p", {}, "The dashboard shows the jobs of the identity your token names."),
    input, el("button", {type: "submit", id: "login-button"}, "Log in"), error);
  form.addEventListener("submit", async (e) => {
    e.preventDefault();
    const r = await fetch("/api/login", {method: "POST", headers: {"Content-Type": "application/json"},
                                         body: JSON.stringify({token: input.value})});
    if (r.ok) { me = null; route(); } else error.textContent = "That token is not known to this server.";
  });
  view.append(form);
  input.focus();
}

// ---- the job list ----------------------------------------------------------------------------
function labelChips(labels) {
  const span = el("span");
  for (const [k, v] of Object.entries(labels || {})) {
    span.append(k === "sweep" ? el("span", {class: "chip"}, el("a", {href: `#/sweep/${encodeURIComponent(v)}`}, `sweep ${v}`))
                              : el("span", {class: "chip"}, `${k}=${v}`));
  }
  return span;
}

function progressCell(job) {
  const p = job.progress || {};
  const total = num(p.total_steps), step = num(p.step);
  const frac = total > 0 ? Math.min(1, step / total) : (job.state === "JOB_STATE_SUCCEEDED" ? 1 : 0);
  return el("td", {}, el("span", {class: "bar"}, Object.assign(el("span"), {style: `width:${(100 * frac).toFixed(1)}%`})),
            `${(100 * frac).toFixed(0)} %`);
}

async function showJobs() {
  leave();
  const table = el("table", {class: "jobs", id: "jobs"});
  view.append(el("h1", {}, "Jobs"), table);
  async function refresh() {
    const {jobs} = await api("/api/jobs");
    const head = el("tr", {}, ...["job", "state", "progress", "simulated", "ETA", "labels"].map((h) => el("th", {}, h)));
    const rows = jobs.map(({job, eta_s}) => {
      const p = job.progress || {};
      return el("tr", {"data-job": job.id},
        el("td", {}, el("a", {href: `#/job/${job.id}`}, job.name || job.id), el("br"), el("span", {class: "id"}, job.id)),
        el("td", {}, el("span", {class: `state ${stateName(job.state)}`}, stateName(job.state))),
        progressCell(job),
        el("td", {}, `${num(p.simulated_time_s || 0).toFixed(2)} / ${num(p.end_time_s || 0).toFixed(2)} s`),
        el("td", {}, job.state === "JOB_STATE_RUNNING" ? duration(eta_s) : "—"),
        el("td", {}, labelChips(job.labels)));
    });
    table.replaceChildren(head, ...rows);
    if (!jobs.length) table.append(el("tr", {}, el("td", {class: "empty", colspan: 6}, "No jobs yet. Submit one with `hotbed submit CASE`.")));
  }
  await refresh();
  const timer = setInterval(() => refresh().catch(() => {}), 2000);
  cleanup.push(() => clearInterval(timer));
}

// ---- charts ----------------------------------------------------------------------------------
function chart(parent, title, series, {yLabel = "", bars = false, xLabel = "t [s]", threshold = null, bands = null, id = null} = {}) {
  const box = el("div", id ? {class: "card", id} : {class: "card"});
  parent.append(box);
  const opts = {
    title, width: 440, height: 230, legend: {live: false},
    scales: {x: {time: false}},
    axes: [{label: xLabel}, {label: yLabel, size: 60}],
    series: [{label: xLabel}, ...series.map((s, i) => Object.assign({stroke: COLORS[i % COLORS.length], width: 2,
                                                                      spanGaps: true}, s))],
    hooks: threshold === null ? {} : {draw: [(u) => {
      const y = u.valToPos(threshold, "y", true), ctx = u.ctx;
      ctx.save(); ctx.strokeStyle = "#d4380d"; ctx.setLineDash([6, 4]); ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.moveTo(u.bbox.left, y); ctx.lineTo(u.bbox.left + u.bbox.width, y); ctx.stroke();
      ctx.restore();
    }]},
  };
  if (bars) Object.assign(opts.series[1], {paths: uPlot.paths.bars({size: [0.8, 40]}), fill: COLORS[0] + "88",
                                          points: {show: false}});
  if (threshold !== null) opts.scales.y = {range: [0, 1]};
  if (bands) opts.bands = bands;
  const u = new uPlot(opts, [[], ...series.map(() => [])], box);
  const fit = () => u.setSize({width: Math.max(300, box.clientWidth - 24), height: 230});
  requestAnimationFrame(fit);
  window.addEventListener("resize", fit);
  cleanup.push(() => { window.removeEventListener("resize", fit); u.destroy(); });
  return u;
}

// The bed from its newest snapshot (/api/jobs/ID/bed, bed_picture_board.h): the spheres in the
// x–z plane coloured by temperature (blue coolest, red hottest of the picture), the members of
// agglomerates outlined, the thicker the larger their body. Shows the column up to a little
// above its highest sphere.
function bedPicture(parent) {
  const canvas = el("canvas", {id: "bed-canvas", width: 260, height: 520});
  const caption = el("div", {class: "caption", id: "bed-time"}, "no snapshot yet");
  parent.append(el("div", {class: "card", id: "bed-card"}, el("div", {class: "card-title"}, "The bed, newest snapshot"), canvas, caption));
  return function draw(p) {
    const n = p.x.length, ctx = canvas.getContext("2d");
    let top = 0, tMin = Infinity, tMax = -Infinity, glued = 0;
    for (let i = 0; i < n; i++) {
      top = Math.max(top, p.z[i] + p.r[i]); tMin = Math.min(tMin, p.t[i]); tMax = Math.max(tMax, p.t[i]);
      if (p.size[i] > 1) glued++;
    }
    const shown = Math.min(p.height_mm, 1.1 * top + 2);
    const scale = Math.min(canvas.width / p.width_mm, canvas.height / shown);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.strokeStyle = "#57606a"; ctx.lineWidth = 1;
    ctx.strokeRect(0.5, canvas.height - shown * scale + 0.5, p.width_mm * scale - 1, shown * scale - 1);
    const span = tMax - tMin > 1e-9 ? tMax - tMin : 1;
    for (let i = 0; i < n; i++) {
      const x = p.x[i] * scale, y = canvas.height - p.z[i] * scale, r = Math.max(1, p.r[i] * scale);
      ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI);
      ctx.fillStyle = `hsl(${240 - 240 * (p.t[i] - tMin) / span}, 85%, 50%)`; ctx.fill();
      if (p.size[i] > 1) { ctx.strokeStyle = "#000"; ctx.lineWidth = Math.min(3, 0.5 + 0.5 * Math.log2(p.size[i])); ctx.stroke(); }
    }
    caption.textContent = `t = ${num(p.time_s).toFixed(2)} s: ${n} spheres, ${glued} in agglomerates; ` +
                          `${(tMin - K).toFixed(1)}–${(tMax - K).toFixed(1)} °C`;
  };
}

// Follows one job's events; calls on.frame(frame), on.state(change), on.alarm(alarm), on.end().
function follow(jobId, on) {
  const source = new EventSource(`/api/jobs/${jobId}/events`);
  const parse = (e) => JSON.parse(e.data);
  source.addEventListener("frame", (e) => on.frame && on.frame(parse(e).stats_frame));
  source.addEventListener("state", (e) => on.state && on.state(parse(e).state_change));
  source.addEventListener("alarm", (e) => on.alarm && on.alarm(parse(e).defluidization_alarm));
  source.addEventListener("log", (e) => on.log && on.log(parse(e).log_line));
  source.addEventListener("end", () => { source.close(); on.end && on.end(); });
  cleanup.push(() => source.close());
  return source;
}

// Redraws at most once per animation frame however fast frames arrive.
function throttled(draw) {
  let pending = false;
  return () => { if (!pending) { pending = true; requestAnimationFrame(() => { pending = false; draw(); }); } };
}

const K = 273.15;
const COLUMNS = {
  agglomerate_count: (f) => num(f.agglomerate_count || 0),
  largest_agglomerate: (f) => num(f.largest_agglomerate || 0),
  pressure_drop_ratio: (f) => num(f.pressure_drop_ratio),
  bubble_fraction: (f) => num(f.bubble_fraction),
  bed_height_mm: (f) => 1000 * num(f.bed_height_m),
  defluidization_index: (f) => num(f.defluidization_index),
  // The forecast as the time of the expected alarm (frame time + time to it), docs/model.md §22.
  forecast_alarm_s: (f) => num(f.time_s || 0) + num(f.defluidization_forecast_s),
  forecast_low_s: (f) => num(f.time_s || 0) + num(f.defluidization_forecast_low_s),
  forecast_high_s: (f) => num(f.time_s || 0) + num(f.defluidization_forecast_high_s),
  mean_particle_c: (f) => num(f.mean_particle_temperature_k) - K,
  outlet_gas_c: (f) => num(f.gas_outlet_temperature_k) - K,
};

// ---- one job ---------------------------------------------------------------------------------
async function showJob(jobId) {
  leave();
  const {job} = await api(`/api/jobs/${jobId}`);
  const banner = el("div", {class: "banner", id: "alarm-banner", hidden: ""});
  const outlook = el("div", {class: "banner outlook", id: "forecast-banner", hidden: ""});
  const facts = el("div", {class: "facts"});
  const grid = el("div", {class: "grid", id: "charts"});
  view.append(el("h1", {}, job.name || job.id, el("small", {class: "id"}, job.id)), banner, outlook, facts, grid);
  const series = {t: []};
  for (const k of Object.keys(COLUMNS)) series[k] = [];
  let latest = null, state = job.state, frames = 0;

  const cAgg = chart(grid, "Agglomerates", [{label: "agglomerates"}, {label: "largest (spheres)"}], {yLabel: "count"});
  const cDp = chart(grid, "Pressure drop and bubbles", [{label: "ΔP / (W/A)"}, {label: "bubble fraction"}], {yLabel: "[-]"});
  const cH = chart(grid, "Bed height", [{label: "bed height [mm]"}], {yLabel: "mm"});
  const cIdx = chart(grid, "Defluidization index", [{label: "index"}], {yLabel: "0 fluidized … 1", threshold: me.alarm_threshold});
  // The expected alarm time with its 80 % interval as a band (series 3 down to series 2).
  const cFc = chart(grid, "Defluidization forecast: expected alarm time",
                    [{label: "expected alarm [s]"}, {label: "low [s]", width: 1}, {label: "high [s]", width: 1}],
                    {yLabel: "s", id: "forecast-chart", bands: [{series: [3, 2], fill: COLORS[1] + "33"}]});
  const cT = chart(grid, "Temperatures", [{label: "mean particle [°C]"}, {label: "outlet gas [°C]"}], {yLabel: "°C"});
  const cHist = chart(grid, "Agglomerate sizes, latest frame", [{label: "agglomerates"}], {xLabel: "spheres per body", yLabel: "count", bars: true});
  const drawBed = bedPicture(grid);
  let bedAsked = 0, bedTime = null, bedLater = null;
  // At most one fetch every 2 s of wall time; a call within that is not dropped but made when
  // the 2 s are up, so the page always ends on the newest picture.
  async function refreshBed() {
    const wait = bedAsked + 2000 - Date.now();
    if (wait > 0) {
      if (!bedLater) bedLater = setTimeout(() => { bedLater = null; refreshBed(); }, wait);
      return;
    }
    bedAsked = Date.now();
    try {
      const p = await api(`/api/jobs/${jobId}/bed`);
      if (p.time_s !== bedTime && p.x.length) { bedTime = p.time_s; drawBed(p); }
    } catch (e) { /* none yet (404), or a job run on a cluster node */ }
  }
  cleanup.push(() => bedLater && clearTimeout(bedLater));
  const cProf = chart(grid, "Temperature above the distributor, latest frame", [{label: "gas [°C]"}, {label: "particles [°C]"}], {xLabel: "height [mm]", yLabel: "°C"});

  // The newest frame's forecast in words, as the CLI says it; hidden while there is none.
  function renderOutlook() {
    const f = latest || {};
    if (state !== "JOB_STATE_RUNNING" || f.defluidization_forecast_s === undefined) { outlook.hidden = true; return; }
    const p = f.progress || {};
    const left = num(p.end_time_s) - num(p.simulated_time_s), wall = num(p.remaining_wall_seconds_estimate);
    const inWall = left > 0 && wall > 0 ? `, about ${duration(num(f.defluidization_forecast_s) * wall / left)} at the present speed` : "";
    outlook.hidden = false;
    outlook.textContent = `Defluidization expected in ${num(f.defluidization_forecast_s).toFixed(1)} s of bed time ` +
      `(${num(f.defluidization_forecast_low_s).toFixed(1)}–${num(f.defluidization_forecast_high_s).toFixed(1)} s)${inWall}`;
  }
  function renderFacts() {
    const p = (latest && latest.progress) || job.progress || {};
    const total = num(p.total_steps), frac = total > 0 ? num(p.step) / total : 0;
    const fact = (value, label, id) => el("div", {id}, el("b", {}, value), el("span", {}, label));
    facts.replaceChildren(
      fact(stateName(state), "state", "job-state"),
      fact(`${(100 * frac).toFixed(0)} %`, "progress"),
      fact(`${num(p.simulated_time_s || 0).toFixed(2)} s`, `simulated of ${num(p.end_time_s || 0).toFixed(2)} s`),
      fact(state === "JOB_STATE_RUNNING" ? duration(num(p.remaining_wall_seconds_estimate)) : "—", "ETA"),
      fact(String(frames), "frames", "frame-count"),
      el("div", {}, labelChips(job.labels), el("span", {}, "labels")));
  }
  const draw = throttled(() => {
    cAgg.setData([series.t, series.agglomerate_count, series.largest_agglomerate]);
    cDp.setData([series.t, series.pressure_drop_ratio, series.bubble_fraction]);
    cH.setData([series.t, series.bed_height_mm]);
    cIdx.setData([series.t, series.defluidization_index]);
    cFc.setData([series.t, series.forecast_alarm_s, series.forecast_low_s, series.forecast_high_s]);
    renderOutlook();
    cT.setData([series.t, series.mean_particle_c, series.outlet_gas_c]);
    if (latest && latest.agglomerate_size) {
      const counts = (latest.agglomerate_size.counts || []).map(num);
      const sizes = counts.map((_, i) => i + 1);
      cHist.setData([sizes.slice(1), counts.slice(1)]);  // bodies of 2 and more spheres
    }
    if (latest && latest.profiles) {
      const pr = latest.profiles;
      cProf.setData([(pr.z_m || []).map((z) => 1000 * z), (pr.gas_temperature_k || []).map((t) => t - K),
                     (pr.particle_temperature_k || []).map((t) => (t === "NaN" ? null : t - K))]);
    }
    renderFacts();
    refreshBed();
  });
  renderFacts();
  refreshBed();
  follow(jobId, {
    frame(f) {
      frames++;
      latest = f;
      series.t.push(num(f.time_s || 0));
      for (const [k, get] of Object.entries(COLUMNS)) { const v = get(f); series[k].push(Number.isFinite(v) ? v : null); }
      draw();
    },
    state(s) { state = s.to_state; draw(); },
    alarm(a) {
      banner.hidden = false;
      banner.replaceChildren(`Defluidization alarm at t = ${num(a.simulated_time_s).toFixed(3)} s: index ${num(a.index).toFixed(2)} ≥ ${num(a.threshold).toFixed(2)}`,
                             el("small", {}, a.message || ""));
    },
  });
}

// ---- a sweep side by side --------------------------------------------------------------------
async function showSweep(sweep) {
  leave();
  const {jobs} = await api("/api/jobs");
  const members = jobs.map((j) => j.job).filter((j) => (j.labels || {}).sweep === sweep).reverse();
  const select = el("select", {id: "metric"},
    ...[["agglomerate_count", "agglomerates"], ["defluidization_index", "defluidization index"],
        ["pressure_drop_ratio", "ΔP / (W/A)"], ["bubble_fraction", "bubble fraction"],
        ["mean_particle_c", "mean particle temperature [°C]"], ["largest_agglomerate", "largest agglomerate"]]
      .map(([v, t]) => el("option", {value: v}, t)));
  const holder = el("div", {class: "card", id: "sweep-chart"});
  view.append(el("h1", {}, `Sweep ${sweep}`, el("small", {}, `${members.length} jobs`)),
              el("div", {class: "controls"}, "Compare ", select), holder);
  // The label that tells the combinations apart (e.g. gas.inlet_temperature_k=393.15).
  const differing = (j) => Object.entries(j.labels || {}).filter(([k]) => k !== "sweep" && k !== "role")
    .map(([k, v]) => `${k.split(".").pop()}=${v}`).join(", ") || j.name || j.id;
  const data = members.map(() => ({t: [], frames: []}));
  let u = null;
  function build() {
    if (u) u.destroy();
    const metric = select.value, get = COLUMNS[metric];
    u = new uPlot({title: select.options[select.selectedIndex].text, width: Math.max(500, holder.clientWidth - 24), height: 380,
                   scales: {x: {time: false}}, axes: [{label: "t [s]"}, {label: "", size: 60}],
                   series: [{label: "t [s]"}, ...members.map((j, i) => ({label: differing(j), stroke: COLORS[i % COLORS.length], width: 2, spanGaps: true,
                                                            points: {show: false}}))]},
                  joined(get), holder);
  }
  // uPlot wants one x array: the union of the jobs' times, each series null where it has none.
  function joined(get) {
    const times = [...new Set(data.flatMap((d) => d.t))].sort((a, b) => a - b);
    const index = new Map(times.map((t, i) => [t, i]));
    const ys = data.map((d) => { const y = new Array(times.length).fill(null); d.frames.forEach((f, i) => { const v = get(f); y[index.get(d.t[i])] = Number.isFinite(v) ? v : null; }); return y; });
    return [times, ...ys];
  }
  const draw = throttled(() => u && u.setData(joined(COLUMNS[select.value])));
  select.addEventListener("change", build);
  build();
  cleanup.push(() => u && u.destroy());
  members.forEach((j, i) => follow(j.id, {frame(f) { data[i].t.push(num(f.time_s || 0)); data[i].frames.push(f); draw(); }}));
}

// ---- routing ---------------------------------------------------------------------------------
async function route() {
  try {
    if (!me) {
      me = await api("/api/me");
      document.getElementById("who").textContent = me.identity;
      document.getElementById("logout").hidden = !me.tokens;
    }
    const [, kind, arg] = location.hash.match(/^#\/(job|sweep)\/(.+)$/) || [];
    if (kind === "job") await showJob(arg);
    else if (kind === "sweep") await showSweep(decodeURIComponent(arg));
    else await showJobs();
  } catch (e) {
    if (e.message !== "unauthorized") { leave(); view.append(el("p", {class: "error"}, e.message)); }
  }
}
document.getElementById("logout").addEventListener("click", async () => {
  await fetch("/api/logout", {method: "POST"}); me = null; showLogin();
});
window.addEventListener("hashchange", route);
route();
