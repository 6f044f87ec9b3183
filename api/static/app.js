// SPDX-License-Identifier: GPL-3.0-or-later
// matfarm web UI: one page, hash routes, plain ES2020 and fetch (docs/api.md is the contract).
//
// URL fragment format:  #/<route>[?token=<token>]
//   #/submit                  the submit form
//   #/jobs[?state=done]       the caller's jobs (optional state filter)
//   #/job/<id>                one job, live
//   #/cluster                 cluster status (operators)
//   #token=<token>            a token alone (opens #/jobs)
// A `token` parameter (URL-encoded) is stored in localStorage and removed from the address bar
// at once, e.g.  http://host:port/#/job/0123abcd?token=mf_xxx  opens that job as that token.
"use strict";

const TOKEN_KEY = "matfarm.token";
const TERMINAL = new Set(["done", "failed", "cancelled"]);
const DOWNLOADS = ["best.py", "best_vlmaterial.py", "best.blend", "best.jpg", "result.json"];
const CLUSTER_REFRESH_MS = 4000;
/** The progress-event schema this page reads (`v` of each event; jobs/events.py SCHEMA_VERSION). */
const EVENT_VERSION = 1;
const SPEC_SHOWN = ["n", "k", "mcmc_iters", "mcmc_scheme", "mcmc_chains", "mcmc_batch",
  "sampler", "model", "preset", "metric", "seed"];

// ---------------------------------------------------------------------------------------------
// Small helpers

/** Build an element: el("div", {class: "x", onclick: f}, "text", child, ...). */
function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (value === undefined || value === null || value === false) continue;
    if (key.startsWith("on")) node.addEventListener(key.slice(2), value);
    else if (key === "dataset") Object.assign(node.dataset, value);
    else node.setAttribute(key, value === true ? "" : value);
  }
  for (const child of children.flat()) {
    if (child === null || child === undefined || child === false) continue;
    node.append(child instanceof Node ? child : String(child));
  }
  return node;
}

const $ = (sel, root = document) => root.querySelector(sel);
const muted = (text) => el("p", { class: "muted" }, text);
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

/** A number for people: 4 significant digits, "–" for none. */
function fmt(x, digits = 4) {
  if (x === null || x === undefined || Number.isNaN(Number(x))) return "–";
  const v = Number(x);
  if (Number.isInteger(v)) return String(v);
  if (Math.abs(v) < 1e-3) return v.toExponential(2);
  return String(Number(v.toPrecision(digits)));
}

const pick = (obj, keys) => Object.fromEntries(keys.filter((k) => obj[k] !== null
  && obj[k] !== undefined).map((k) => [k, obj[k]]));
const pct = (x) => (x === null || x === undefined ? "–" : `${(100 * x).toFixed(1)} %`);
const when = (t) => (t ? new Date(t * 1000).toLocaleString() : "–");
const candName = (i) => `candidates/cand_${String(i).padStart(3, "0")}.jpg`;

function randomKey() {
  const bytes = crypto.getRandomValues(new Uint8Array(16));
  return Array.from(bytes, (b) => b.toString(16).padStart(2, "0")).join("");
}

// ---------------------------------------------------------------------------------------------
// Token and API

class ApiError extends Error {
  constructor(status, code, message) {
    super(message);
    this.status = status;
    this.code = code;
  }
}

const token = () => localStorage.getItem(TOKEN_KEY) || "";

/** fetch() an API path with the bearer token; throws ApiError on a 4xx/5xx answer. */
async function api(path, opts = {}) {
  const headers = new Headers(opts.headers || {});
  if (token()) headers.set("Authorization", `Bearer ${token()}`);
  const res = await fetch(path, { ...opts, headers });
  if (!res.ok) throw await apiError(res);
  return res;
}

async function apiError(res) {
  let code = `http_${res.status}`;
  let message = res.statusText || "request failed";
  try {
    const body = await res.json();
    code = body?.error?.code || code;
    message = body?.error?.message || message;
  } catch (_) { /* not JSON */ }
  return new ApiError(res.status, code, message);
}

const apiJson = async (path, opts) => (await api(path, opts)).json();

function postJson(path, body) {
  return apiJson(path, { method: "POST", headers: { "Content-Type": "application/json" },
    body: JSON.stringify(body) });
}

function errorBox(err) {
  const code = err instanceof ApiError ? err.code : "error";
  return el("div", { class: "error", role: "alert" },
    el("strong", {}, code), " ", err.message || String(err));
}

// ---------------------------------------------------------------------------------------------
// Page lifetime: each route gets an AbortController, timers and object URLs, dropped on leave

let page = null;

function newPage() {
  if (page) {
    page.abort.abort();
    page.timers.forEach(clearInterval);
    page.urls.forEach((url) => URL.revokeObjectURL(url));
  }
  page = { abort: new AbortController(), timers: [], urls: [] };
  return page;
}

/** An object URL for a job artifact (fetched with the auth header). */
async function artifactUrl(jobId, name) {
  return fetchedUrl(`/v1/jobs/${jobId}/artifacts/${name}`);
}

/** An object URL for any API download (fetched with the auth header). */
async function fetchedUrl(path) {
  const res = await api(path, { signal: page.abort.signal });
  const url = URL.createObjectURL(await res.blob());
  page.urls.push(url);
  return url;
}

/** An <img> that loads the artifact; shows a note instead when it cannot. */
function artifactImg(jobId, name, alt) {
  const img = el("img", { alt });
  const box = el("div", { class: "img-box" }, img);
  artifactUrl(jobId, name).then((url) => { img.src = url; }).catch((err) => {
    if (err.name !== "AbortError") box.replaceChildren(el("span", { class: "muted" }, "no image"));
  });
  return box;
}

/** A download link: fetched as a blob on click, then saved under its name. */
function downloadLink(jobId, name) {
  return fileLink(`/v1/jobs/${jobId}/artifacts/${name}`, name.split("/").pop(), name);
}

/** A link that fetches ``path`` with the auth header, then saves it as ``filename``. */
function fileLink(path, filename, label) {
  return el("a", { href: "#", class: "download", dataset: { name: label }, onclick: async (ev) => {
    const link = ev.currentTarget;
    if (link.download) return; // already fetched: let the browser save it
    ev.preventDefault();
    try {
      link.href = await fetchedUrl(path);
      link.download = filename;
      link.click();
    } catch (err) {
      link.after(errorBox(err));
    }
  } }, label);
}

// ---------------------------------------------------------------------------------------------
// Router

/** Split the fragment into route parts and parameters; store and strip a token parameter. */
function parseHash() {
  let frag = location.hash.replace(/^#/, "");
  if (!frag.startsWith("/") && frag.includes("=")) frag = `/?${frag}`;
  const [path, query = ""] = frag.split("?", 2);
  const params = new URLSearchParams(query);
  if (params.has("token")) {
    localStorage.setItem(TOKEN_KEY, params.get("token"));
    params.delete("token");
    const rest = params.toString();
    const clean = `#${path && path !== "/" ? path : "/jobs"}${rest ? `?${rest}` : ""}`;
    history.replaceState(null, "", clean);
    return { ...parseHash(), tookToken: true };
  }
  return { parts: path.split("/").filter(Boolean), params, tookToken: false };
}

const ROUTES = { submit: viewSubmit, jobs: viewJobs, job: viewJob, cluster: viewCluster };

let meShown = false;

function route() {
  const { parts, params, tookToken } = parseHash();
  if (tookToken || !meShown) {
    meShown = true;
    loadMe();
  }
  const name = ROUTES[parts[0]] ? parts[0] : "jobs";
  document.querySelectorAll("nav a").forEach((a) =>
    a.classList.toggle("active", a.dataset.route === name));
  newPage();
  const view = $("#view");
  view.replaceChildren();
  view.dataset.route = name;
  if (!token()) {
    view.append(el("p", { class: "notice" }, "Enter an API token above to start."));
    return;
  }
  ROUTES[name](view, parts.slice(1), params).catch((err) => {
    if (err.name === "AbortError") return;
    console.error(`#/${name}:`, err);
    view.append(errorBox(err));
  });
}

async function loadMe() {
  const me = $("#me");
  if (!token()) {
    me.textContent = "not signed in";
    $("#nav-cluster").hidden = true;
    return;
  }
  try {
    const who = await apiJson("/v1/me");
    me.textContent = `${who.owner} (${who.role})`;
    $("#nav-cluster").hidden = who.role !== "operator";
  } catch (err) {
    me.textContent = `token refused: ${err.message}`;
  }
}

function setupHeader() {
  $("#token-form").addEventListener("submit", (ev) => {
    ev.preventDefault();
    const value = $("#token-input").value.trim();
    if (value) localStorage.setItem(TOKEN_KEY, value);
    $("#token-input").value = "";
    loadMe();
    route();
  });
  $("#sign-out").addEventListener("click", () => {
    localStorage.removeItem(TOKEN_KEY);
    loadMe();
    route();
  });
}

// ---------------------------------------------------------------------------------------------
// #/submit

const SPEC_FIELDS = [
  // [name, label, kind, default or options]
  ["sampler", "Sampler", "select", ["library", "hf", "vllm", "openai"]],
  ["model", "Model (model samplers)", "text", ""],
  ["n", "N (most candidates)", "number", 50],
  ["k", "K (valid to keep)", "number", 20],
  ["mcmc_iters", "MCMC iterations", "number", 200],
  ["mcmc_chains", "Chains", "number", 1],
  ["mcmc_batch", "Batch", "number", 1],
  ["mcmc_scheme", "MCMC scheme", "select", ["paper", "fast"]],
  ["preset", "Render preset", "select", ["default", "draft", "quality", "gpu", "eevee"]],
  ["metric", "Metric", "select",
    ["auto", "appearance", "texture-swd", "style", "swd", "swd-vgg19", "swd-pyramid", "clip"]],
  ["seed", "Seed", "number", 0],
  ["priority", "Priority", "select", ["normal", "high", "low"]],
];

function specInput([name, , kind, dflt]) {
  if (kind === "select") {
    return el("select", { name }, dflt.map((o) => el("option", { value: o }, o)));
  }
  return el("input", { name, type: kind, value: dflt, min: kind === "number" ? 0 : null });
}

async function viewSubmit(view) {
  let key = randomKey(); // one per submission; a retry of the same form reuses it
  const status = el("div", { id: "submit-status" });
  const form = el("form", { id: "submit-form", class: "card grid-form" },
    el("label", { class: "wide" }, "Image",
      el("input", { type: "file", name: "image", accept: "image/*", required: true })),
    SPEC_FIELDS.map((f) => el("label", {}, f[1], specInput(f))),
    el("div", { class: "wide actions" }, el("button", { type: "submit" }, "Submit job")));
  form.addEventListener("input", () => { key = randomKey(); });
  form.addEventListener("submit", async (ev) => {
    ev.preventDefault();
    status.replaceChildren(muted("Submitting…"));
    try {
      const job = await submitJob(form, key);
      location.hash = `#/job/${job.id}`;
    } catch (err) {
      status.replaceChildren(errorBox(err));
    }
  });
  view.append(el("h1", {}, "Submit a job"), form, status);
}

function specFromForm(form) {
  const spec = {};
  for (const [name, , kind] of SPEC_FIELDS) {
    const raw = form.elements[name].value.trim();
    if (raw === "") continue;
    spec[name] = kind === "number" ? Number(raw) : raw;
  }
  return spec;
}

async function submitJob(form, key) {
  const body = new FormData();
  body.append("image", form.elements.image.files[0]);
  body.append("spec", JSON.stringify(specFromForm(form)));
  return apiJson("/v1/jobs", { method: "POST", body, headers: { "Idempotency-Key": key } });
}

// ---------------------------------------------------------------------------------------------
// #/jobs

async function viewJobs(view, _parts, params) {
  const state = params.get("state") || "";
  const filter = el("select", { id: "state-filter", onchange: (ev) => {
    location.hash = ev.target.value ? `#/jobs?state=${ev.target.value}` : "#/jobs";
  } }, ["", "queued", "running", "done", "failed", "cancelled"].map((s) =>
    el("option", { value: s, selected: s === state }, s || "all states")));
  const body = el("tbody");
  const more = el("button", { class: "secondary", hidden: true }, "Load more");
  view.append(el("div", { class: "title-row" }, el("h1", {}, "Jobs"), filter),
    el("table", { id: "jobs", class: "card" }, el("thead", {}, el("tr", {},
      ["id", "state", "created", "n / k", "best loss", ""].map((h) => el("th", {}, h)))), body),
    more);
  let cursor = null;
  const load = async () => {
    const q = new URLSearchParams({ limit: "25" });
    if (state) q.set("state", state);
    if (cursor) q.set("cursor", cursor);
    const data = await apiJson(`/v1/jobs?${q}`, { signal: page.abort.signal });
    data.jobs.forEach((job) => body.append(jobRow(job)));
    if (!body.children.length) body.append(el("tr", {}, el("td", { colspan: 6, class: "muted" },
      "No jobs yet.")));
    cursor = data.next_cursor;
    more.hidden = !cursor;
  };
  more.addEventListener("click", () => load().catch((err) => view.append(errorBox(err))));
  await load();
}

function jobRow(job) {
  if (job.kind && job.kind !== "run") return batchRow(job);
  const s = job.summary || {};
  const p = job.progress || {};
  const n = s.n ?? p.n;
  const k = s.k ?? p.k;
  return el("tr", { class: "job-row", dataset: { id: job.id } },
    el("td", { class: "mono" }, el("a", { href: `#/job/${job.id}` }, job.id)),
    el("td", {}, stateBadge(job.state)),
    el("td", {}, when(job.created)),
    el("td", {}, n === undefined ? "–" : `${n} / ${k}`),
    el("td", {}, fmt(s.best_loss ?? p.best_loss)),
    el("td", {}, el("a", { href: `#/job/${job.id}` }, "open"), " ",
      job.state === "done" ? downloadLink(job.id, "result.json") : null));
}

/** A batch (eval, library, augment) in the job list: its items and its outputs as a zip. */
function batchRow(job) {
  const p = job.progress || {};
  const items = p.items_total === undefined ? "–"
    : `${(p.items_done || 0) + (p.items_failed || 0)} / ${p.items_total} items`;
  return el("tr", { class: "job-row batch-row", dataset: { id: job.id } },
    el("td", { class: "mono" }, job.id),
    el("td", {}, stateBadge(job.state)),
    el("td", {}, when(job.created)),
    el("td", {}, `${job.kind}: ${items}`),
    el("td", {}, p.items_failed ? `${p.items_failed} failed` : "–"),
    el("td", {}, TERMINAL.has(job.state)
      ? fileLink(`/v1/batches/${job.id}/archive`, `matfarm-${job.id}.zip`, "outputs.zip")
      : null));
}

const stateBadge = (state) => el("span", { class: `state state-${state}` }, state);

// ---------------------------------------------------------------------------------------------
// #/job/<id>

async function viewJob(view, parts) {
  const id = parts[0];
  const job = await apiJson(`/v1/jobs/${id}`, { signal: page.abort.signal });
  const ui = new JobView(view, job);
  await ui.follow();
}

/** One job's page; `handle` takes each event, `finish` adds the result when the job ended. */
class JobView {
  constructor(view, job) {
    this.job = job;
    this.id = job.id;
    this.cards = new Map();
    this.proposals = new Map();
    this.startLoss = null;
    // A finished job's candidate files are known: surplus ones (past n) were removed.
    this.files = TERMINAL.has(job.state) ? new Set(job.artifacts || []) : null;
    this.build(view);
    this.setState(job.state);
    if (job.progress) this.progress(job.progress);
  }

  build(view) {
    const spec = this.job.spec || {};
    this.stage = el("span", { id: "job-stage", class: "muted" });
    this.cancel = el("button", { id: "cancel", class: "danger", hidden: true,
      onclick: () => this.doCancel() }, "Cancel");
    this.bars = { valid: bar("bar-valid", "valid"), tried: bar("bar-tried", "tried"),
      mcmc: bar("bar-mcmc", "MCMC") };
    this.list = el("div", { id: "candidates" });
    this.plot = el("div", { id: "mcmc-plot" }, muted("No MCMC steps yet."));
    this.best = el("div", { id: "best" }, muted("When the job is done."));
    this.result = el("div", { id: "result" }, muted("When the job is done."));
    this.notes = el("div", { id: "job-notes" });
    this.versionNote = el("div", { id: "job-version-note" });
    this.stateNode = el("span", { id: "job-state", class: "state" });
    view.append(
      el("div", { class: "title-row" },
        el("h1", {}, "Job ", el("span", { class: "mono" }, this.id)),
        this.stateNode, this.stage, this.cancel),
      muted(`${this.job.owner} · priority ${this.job.priority} · created `
        + when(this.job.created)),
      this.notes, this.versionNote,
      el("section", { class: "grid-3" },
        el("div", { class: "card" }, el("h2", {}, "Input"),
          artifactImg(this.id, "input.jpg", "input image")),
        el("div", { class: "card" }, el("h2", {}, "Best render"), this.best),
        el("div", { class: "card" }, el("h2", {}, "Progress"),
          Object.values(this.bars).map((b) => b.node), el("h2", {}, "Spec"),
          kvTable("job-spec", pick(spec, SPEC_SHOWN)))),
      el("section", { class: "grid-2" },
        el("div", { class: "card" }, el("h2", {}, "Result"), this.result),
        el("div", { class: "card" }, el("h2", {}, "MCMC loss"), this.plot, plotLegend())),
      el("section", { class: "card" }, el("h2", {}, "Candidates"), this.list));
  }

  setState(state) {
    this.stateNode.textContent = state;
    this.stateNode.className = `state state-${state}`;
    this.cancel.hidden = !(state === "queued" || state === "running");
    this.job.state = state;
  }

  progress(p) {
    if (p.stage) this.stage.textContent = p.stage;
    if (p.k_target !== undefined) this.bars.valid.set(p.k, p.k_target);
    if (p.n_max !== undefined) this.bars.tried.set(p.tried, p.n_max);
    const done = p.mcmc_done ?? p.done;
    const total = p.mcmc_total ?? p.total;
    if (total !== undefined) this.bars.mcmc.set(done, total);
  }

  /** Handle one event; true when it says the job ended. */
  handle(type, data) {
    if (type === "state") {
      this.setState(data.state);
      if (data.error) this.notes.replaceChildren(errorBox({ message: data.error }));
      return TERMINAL.has(data.state);
    }
    if (type === "library" || type === "colour_fit" || type === "sampler") this.stage.textContent = `${type}: ${data.state}`;
    if (type === "resume") {
      this.stage.textContent = `resumed by ${data.runner}, ${data.renders_kept ?? 0} renders kept`;
    }
    if (type === "sampling") {
      this.stage.textContent = "sampling";
      this.bars.valid.set(data.k, data.k_target);
      this.bars.tried.set(data.tried, data.n_max);
      if (data.candidate) this.addCandidate(data.candidate);
    }
    if (type === "budget") {
      this.stage.textContent = `render budget used (${Math.round(data.used_s)} of ` +
        `${Math.round(data.budget_s)} worker-seconds): finishing with what it has`;
    }
    if (type === "batch") {
      this.stage.textContent = `${data.kind}: ${data.done + data.failed} of ${data.total} ` +
        `items, ${data.failed} failed`;
    }
    if (type === "mcmc") {
      const considered = data.considered ?? data.done;
      this.stage.textContent = `mcmc: ${data.done} rendered of ${considered} considered`;
      this.bars.mcmc.set(data.done, data.total);
      if (data.start_loss !== undefined) this.startLoss = data.start_loss;
      (data.proposals || []).forEach((p) => this.proposals.set(p.index, p));
      this.plot.replaceChildren(lossPlot([...this.proposals.values()], this.startLoss));
    }
    return false;
  }

  addCandidate(c) {
    const card = candidateCard(this.id, c, !this.files || this.files.has(candName(c.index)));
    const old = this.cards.get(c.index);
    if (old) old.replaceWith(card);
    else {
      const next = [...this.cards.keys()].filter((i) => i > c.index).sort((a, b) => a - b)[0];
      this.list.insertBefore(card, next === undefined ? null : this.cards.get(next));
    }
    this.cards.set(c.index, card);
  }

  /** Read the event stream to its end, resuming with Last-Event-ID when it drops early. */
  async follow() {
    const signal = page.abort.signal;
    let lastId = null; // a finished job's stream replays it from the start, then ends
    for (let attempt = 0; ; attempt++) {
      try {
        const headers = lastId ? { "Last-Event-ID": lastId } : {};
        const res = await api(`/v1/jobs/${this.id}/events`, { headers, signal });
        for await (const ev of sseEvents(res)) {
          lastId = ev.id || lastId;
          attempt = 0;
          if (this.take(ev)) return this.finish();
        }
      } catch (err) {
        if (signal.aborted || (err instanceof ApiError && err.status < 500)) throw err;
        console.warn("event stream dropped:", err);
        this.notes.replaceChildren(muted(`stream dropped (${err.message}); reconnecting…`));
      }
      // Ended early or failed: a job that has ended meanwhile needs no more of its stream.
      if (await this.endedAnyway().catch(() => false)) return this.finish();
      await sleep(Math.min(500 * 2 ** attempt, 8000));
    }
  }

  /** One event; a malformed one is logged and skipped. True when the job ended. */
  take(ev) {
    try {
      const data = JSON.parse(ev.data);
      this.checkVersion(data.v);
      return this.handle(ev.event, data);
    } catch (err) {
      console.warn(`skipped ${ev.event} event ${ev.id}:`, err);
      return false;
    }
  }

  /** Events of a newer schema than this page's are still read by field, with a note once. */
  checkVersion(v) {
    if (v === undefined || v <= EVENT_VERSION || this.newerEvents) return;
    this.newerEvents = true;
    this.versionNote.replaceChildren(muted(`The service sends progress events of version ${v};` +
      ` this page reads version ${EVENT_VERSION} and shows what it knows. Reload the page.`));
  }

  async endedAnyway() {
    const job = await apiJson(`/v1/jobs/${this.id}`, { signal: page.abort.signal });
    this.setState(job.state);
    return TERMINAL.has(job.state);
  }

  async finish() {
    this.notes.replaceChildren();
    this.job = await apiJson(`/v1/jobs/${this.id}`, { signal: page.abort.signal });
    this.setState(this.job.state);
    this.progress(this.job.progress || {});
    this.stage.textContent = "";
    if (this.job.error) this.notes.replaceChildren(errorBox({ message: this.job.error }));
    const names = new Set(this.job.artifacts || []);
    if (!names.has("result.json")) {
      this.best.replaceChildren(muted(`No result: the job is ${this.job.state}.`));
      this.result.replaceChildren(muted(this.job.error || "No result."));
      return;
    }
    const result = await (await api(`/v1/jobs/${this.id}/artifacts/result.json`,
      { signal: page.abort.signal })).json();
    this.reconcile(result, names);
    this.result.replaceChildren(...resultSection(this.id, this.job, result, names));
    this.best.replaceChildren(names.has("best.jpg")
      ? artifactImg(this.id, "best.jpg", "best render")
      : muted("No valid material."));
  }

  /** The counted candidates are result.json's; surplus ones rendered past n are set apart. */
  reconcile(result, names) {
    this.files = names;
    for (const c of result.candidates) {
      const card = this.cards.get(c.index);
      if (!card || !card.classList.contains(c.valid ? "valid" : "invalid")) this.addCandidate(c);
    }
    for (const [index, card] of this.cards) {
      if (index >= result.candidates.length) {
        card.classList.remove("candidate", "valid", "invalid");
        card.classList.add("surplus");
        card.title = "rendered after the K-th valid candidate: not counted";
        card.querySelector(".badge").textContent = "NOT COUNTED";
      }
    }
    if (result.mcmc && result.mcmc.length) {
      result.mcmc.forEach((p) => this.proposals.set(p.index, p));
      const start = this.startLoss ?? (result.best ? result.best.selected_loss : null);
      this.plot.replaceChildren(lossPlot([...this.proposals.values()], start));
    }
  }

  async doCancel() {
    try {
      const job = await apiJson(`/v1/jobs/${this.id}/cancel`, { method: "POST" });
      if (job && job.state) this.setState(job.state);
    } catch (err) {
      this.notes.replaceChildren(errorBox(err));
    }
  }
}

/** A labelled progress bar; set(done, total). */
function bar(id, label) {
  const fill = el("div", { class: "fill" });
  const text = el("span", { class: "bar-text" }, "–");
  const node = el("div", { id, class: "bar-row" }, el("span", { class: "bar-label" }, label),
    el("div", { class: "bar" }, fill), text);
  return { node, set(done, total) {
    if (total === undefined || total === null) return;
    const frac = total > 0 ? Math.min(1, (done || 0) / total) : 0;
    fill.style.width = `${(100 * frac).toFixed(1)}%`;
    text.textContent = `${done ?? 0} / ${total}`;
  } };
}

function candidateCard(jobId, c, withImage) {
  const kind = c.valid ? "valid" : "invalid";
  const img = c.valid && c.jpeg_bytes > 0 && withImage
    ? artifactImg(jobId, candName(c.index), `candidate ${c.index}`)
    : el("div", { class: "img-box empty" }, c.valid ? el("span", { class: "muted" }, "no image")
      : el("span", { class: "cross" }, "✕"));
  return el("div", { class: `candidate ${kind}`, dataset: { index: c.index } }, img,
    el("div", { class: "cand-head" }, el("span", { class: "index" }, `#${c.index}`),
      el("span", { class: `badge ${kind}` }, kind.toUpperCase())),
    el("div", { class: "origin mono", title: c.origin }, c.origin),
    c.valid
      ? el("div", { class: "loss", dataset: { value: c.loss } }, `loss ${fmt(c.loss)}`)
      : [el("div", { class: "error-kind mono" }, c.error_kind || "invalid"),
        el("div", { class: "reason" }, c.reason || "")]);
}

// ---------------------------------------------------------------------------------------------
// Server-sent events over fetch (EventSource cannot send the Authorization header)

/** Yield {id, event, data} for each event of an SSE response body. */
async function* sseEvents(res) {
  const reader = res.body.pipeThrough(new TextDecoderStream()).getReader();
  let buf = "";
  let ev = { id: null, event: "message", data: [] };
  for (;;) {
    const { value, done } = await reader.read();
    if (done) return;
    buf += value;
    let nl;
    while ((nl = buf.indexOf("\n")) >= 0) {
      const line = buf.slice(0, nl).replace(/\r$/, "");
      buf = buf.slice(nl + 1);
      if (line === "") {
        if (ev.data.length) yield { id: ev.id, event: ev.event, data: ev.data.join("\n") };
        ev = { id: null, event: "message", data: [] };
      } else if (!line.startsWith(":")) {
        const colon = line.indexOf(":");
        const field = colon < 0 ? line : line.slice(0, colon);
        const val = colon < 0 ? "" : line.slice(colon + 1).replace(/^ /, "");
        if (field === "data") ev.data.push(val);
        else if (field === "event") ev.event = val;
        else if (field === "id") ev.id = val;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// MCMC plot: x = proposal index, y = loss; one line per chain (its current loss), dots for
// each valid proposal's loss (filled when accepted), a dashed line at the start loss

const SVG = "http://www.w3.org/2000/svg";

function svg(tag, attrs = {}, ...children) {
  const node = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  node.append(...children);
  return node;
}

function lossPlot(proposals, startLoss) {
  const W = 720, H = 280, L = 64, R = 16, T = 14, B = 34;
  const ps = [...proposals].sort((a, b) => a.index - b.index);
  const ys = ps.flatMap((p) => [p.current_loss, p.loss]).concat([startLoss])
    .filter((v) => typeof v === "number" && Number.isFinite(v));
  if (!ps.length || !ys.length) return muted("No MCMC steps yet.");
  let [lo, hi] = [Math.min(...ys), Math.max(...ys)];
  const pad = (hi - lo) * 0.08 || Math.abs(hi) * 0.05 || 1e-3;
  [lo, hi] = [lo - pad, hi + pad];
  const xMax = Math.max(1, ps[ps.length - 1].index);
  const x = (i) => L + (i / xMax) * (W - L - R);
  const y = (v) => T + (1 - (v - lo) / (hi - lo)) * (H - T - B);
  const plot = svg("svg", { viewBox: `0 0 ${W} ${H}`, role: "img",
    "aria-label": "MCMC loss per proposal" });
  plot.append(axes(W, H, L, R, T, B, lo, hi, xMax, y));
  if (typeof startLoss === "number") {
    const ys0 = y(startLoss);
    plot.append(svg("line", { class: "start", x1: L, x2: W - R, y1: ys0, y2: ys0 }));
  }
  const chains = new Map();
  ps.forEach((p) => chains.set(p.chain, [...(chains.get(p.chain) || []), p]));
  for (const [chain, list] of chains) {
    const pts = list.map((p) => `${x(p.index).toFixed(1)},${y(p.current_loss).toFixed(1)}`);
    plot.append(svg("polyline", { class: `chain chain-${chain % 6}`, points: pts.join(" ") }));
  }
  for (const p of ps.filter((q) => q.valid && typeof q.loss === "number")) {
    plot.append(svg("circle", { class: p.accepted ? "dot accepted" : "dot", r: 3.5,
      cx: x(p.index).toFixed(1), cy: y(p.loss).toFixed(1) },
    svg("title", {}, `#${p.index} chain ${p.chain}: loss ${fmt(p.loss)}`
      + (p.accepted ? " (accepted)" : ""))));
  }
  return plot;
}

function plotLegend() {
  const key = (cls, label) => [el("span", { class: cls }), label];
  return el("p", { class: "legend muted" }, key("key-line", "chain's loss"),
    key("key-dot", "proposal"), key("key-dot on", "accepted"), key("key-dash", "start loss"));
}

function axes(W, H, L, R, T, B, lo, hi, xMax, y) {
  const g = svg("g", { class: "axes" });
  g.append(svg("line", { x1: L, x2: L, y1: T, y2: H - B }),
    svg("line", { x1: L, x2: W - R, y1: H - B, y2: H - B }));
  for (const v of [lo, (lo + hi) / 2, hi]) {
    g.append(svg("text", { x: L - 6, y: y(v) + 4, "text-anchor": "end" }, fmt(v, 3)));
  }
  g.append(svg("text", { x: L, y: H - B + 16, "text-anchor": "middle" }, "0"),
    svg("text", { x: W - R, y: H - B + 16, "text-anchor": "end" }, String(xMax)),
    svg("text", { x: (L + W - R) / 2, y: H - 4, "text-anchor": "middle" }, "proposal"));
  return g;
}

// ---------------------------------------------------------------------------------------------
// Result: the summary table and download links

function resultSection(jobId, job, result, names) {
  const s = job.summary || {};
  const best = result.best || {};
  const rows = [
    ["metric", s.metric ?? result.metric, "summary-metric"],
    ["n", s.n ?? result.n, "summary-n"],
    ["k", s.k ?? result.k, "summary-k"],
    ["correctness", s.correctness ?? result.correctness, "summary-correctness"],
    ["selected loss", s.selected_loss ?? best.selected_loss, "summary-selected-loss"],
    ["best loss", s.best_loss ?? best.loss, "summary-best-loss"],
    ["improvement", s.improvement ?? best.improvement, "summary-improvement"],
    ["origin", s.origin ?? best.origin, "summary-origin"],
  ];
  const show = (label, v) => (label === "correctness" || label === "improvement" ? pct(v)
    : typeof v === "number" ? fmt(v) : v ?? "–");
  const table = el("table", { id: "summary" }, el("tbody", {}, rows.map(([label, v, id]) =>
    el("tr", {}, el("th", {}, label),
      el("td", { id, dataset: { value: v ?? "" } }, show(label, v))))));
  const links = DOWNLOADS.filter((n) => names.has(n))
    .map((n) => el("li", {}, downloadLink(jobId, n)));
  return [table, el("ul", { id: "downloads" }, links)];
}

// ---------------------------------------------------------------------------------------------
// #/cluster

async function viewCluster(view) {
  const box = el("div", { id: "cluster" });
  const status = el("div", { id: "pool-status" });
  const input = el("input", { type: "number", name: "workers", min: 1, required: true });
  const form = el("form", { id: "pool-form", class: "inline-form" },
    el("label", {}, "Render workers ", input), el("button", { type: "submit" }, "Resize pool"));
  form.addEventListener("submit", async (ev) => {
    ev.preventDefault();
    try {
      await postJson("/v1/cluster/pool", { workers: Number(input.value) });
      status.replaceChildren(muted(`asked for ${input.value} workers`));
      await refresh();
    } catch (err) {
      status.replaceChildren(errorBox(err));
    }
  });
  const refresh = async () => {
    const c = await apiJson("/v1/cluster", { signal: page.abort.signal });
    box.replaceChildren(clusterView(c));
    if (input.value === "") input.value = c.desired_workers ?? c.workers ?? "";
  };
  view.append(el("h1", {}, "Cluster"), box);
  await refresh(); // an operator's page: the resize form only after a first answer
  view.append(el("section", { class: "card" }, form, status));
  page.timers.push(setInterval(() => refresh().catch((err) => {
    if (err.name !== "AbortError") box.replaceChildren(errorBox(err));
  }), CLUSTER_REFRESH_MS));
}

/** The answer of GET /v1/cluster (api/deps.py Context.cluster_state). */
function clusterView(c) {
  const stat = (id, label, value) => el("div", { class: "stat card" },
    el("div", { class: "stat-value", id }, value ?? "–"),
    el("div", { class: "stat-label" }, label));
  const runners = c.runners || [];
  return el("div", { class: "stack" },
    el("div", { class: "stats" },
      stat("cluster-workers", "workers", c.workers),
      stat("cluster-desired", "desired workers", c.desired_workers),
      stat("cluster-utilisation", "utilisation", pct(c.utilisation)),
      stat("cluster-busy", "busy", c.busy),
      stat("cluster-runners", "runners", runners.length),
      stat("cluster-isolation", "worker isolation", (c.isolation || []).join(", ") || null)),
    el("div", { class: "grid-2" },
      el("div", { class: "card" }, el("h2", {}, "Queue depth"),
        kvTable("cluster-queue", c.queue_depth)),
      el("div", { class: "card" }, el("h2", {}, "Jobs by state"),
        kvTable("cluster-jobs", c.jobs_by_state))),
    runners.length ? el("div", { class: "card" }, el("h2", {}, "Runners"),
      listTable("cluster-runner-list", runners)) : null);
}

function kvTable(id, obj) {
  if (!obj || typeof obj !== "object") return el("p", { id, class: "muted" }, obj ?? "–");
  return el("table", { id, class: "kv" }, el("tbody", {}, Object.entries(obj).map(([k, v]) =>
    el("tr", {}, el("th", {}, k), el("td", {}, typeof v === "object" ? JSON.stringify(v) : v)))));
}

function listTable(id, rows) {
  const objs = rows.map((r) => (r && typeof r === "object" ? r : { value: r }));
  const cols = [...new Set(objs.flatMap(Object.keys))];
  return el("table", { id, class: "kv" },
    el("thead", {}, el("tr", {}, cols.map((h) => el("th", {}, h)))),
    el("tbody", {}, objs.map((r) => el("tr", {}, cols.map((h) => el("td", {},
      h === "time" ? when(r[h]) : typeof r[h] === "object" && r[h] !== null
        ? JSON.stringify(r[h]) : r[h] ?? ""))))));
}

// ---------------------------------------------------------------------------------------------

setupHeader();
window.addEventListener("hashchange", route);
route();
