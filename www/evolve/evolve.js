// Evolve mode: NSGA-II on one deception case, live in the page. The run lives in
// a coordinator worker (coordinator.js) that drives a pool of evaluation workers
// (pool.js, worker.js); this module, on the main thread, only reads the controls, draws
// the charts, keeps the run in localStorage and talks to the other modes through events.
// It also starts the train panel (train.js).
//
// Events (window, CustomEvent) — the contract with the other modes, also in README.md:
//   'feint:watch'  dispatched when a front member is clicked (or "Watch" pressed):
//                  detail = {speeds, goal, input, genes, label, objectives}
//                  with genes the 644-character packed string of the feint-front format;
//                  the playground's watch mode replays that member.
//   'feint:llp'    listened for (train.js dispatches it): detail = {speeds, json, label},
//                  json a feint-llp file; it becomes selectable as the run's LLP.
//
// Contract with the e2e tests (xtask/src/e2e/evolve_tests.rs), on #evolve-panel's dataset:
//   status          idle | starting | running | paused | done | stopped | imported | failed
//   generation, gens, evaluations, frontSize, workers, savedGeneration (last checkpoint kept)
//   chartFrames     front-chart redraws; watchCount  feint:watch events dispatched
//   wallS           the run's wall time (sum of generation times), startedMs / doneMs
//                   (performance.now() at Start and at the end)
// and ids in index.html (section #evolve-panel): ev-*. window.__evSaves lists the
// checkpoint writes, [performance.now(), ms taken, characters] (cargo xtask bench-web);
// window.__evMsgSlow the slowest handling of each coordinator message type, ms.
//
// localStorage (a run survives a reload): KEYS below. The checkpoint is the core's
// complete optimiser state with packed genes (WebEvolve::checkpoint, about 650 KB at
// population 1000), saved as the run goes at a rate that keeps its cost small.

import { drawFront, drawLines, hit, grouped } from './charts.js';
import { PALETTE } from '../lib/palette.js';
import { startTrainPanel } from './train.js';
import { runRules, checkSavedMeta } from '../pkg/feint.js';
import { $, errorText, showError as say, reportError } from '../lib/dom.js';
import { shippedLlp } from '../lib/assets.js';
import { loadCore, fillScenarioSelects } from '../lib/core.js';

const KEYS = {
  checkpoint: 'feint.evolve.v1.checkpoint',
  llp: 'feint.evolve.v1.llp',
  meta: 'feint.evolve.v1.meta',
  front: 'feint.evolve.v1.front',
};

// How many earlier fronts fade behind the current one.
const HISTORY = 8;

// The paper's preset and the bounds of a run, from the core (runRules, src/web/rules.rs).
async function rules() {
  await loadCore();
  return runRules();
}

function storage() {
  try {
    return window.localStorage;
  } catch {
    return null; // disabled storage (some privacy modes)
  }
}

function start() {
  const panel = $('evolve-panel');
  const data = panel.dataset;
  const el = {
    speeds: $('ev-speeds'),
    goal: $('ev-goal'),
    input: $('ev-input'),
    pop: $('ev-pop'),
    gens: $('ev-gens'),
    crossover: $('ev-crossover'),
    mutation: $('ev-mutation'),
    seed: $('ev-seed'),
    workers: $('ev-workers'),
    llp: $('ev-llp'),
    start: $('ev-start'),
    pause: $('ev-pause'),
    resume: $('ev-resume'),
    stop: $('ev-stop'),
    paper: $('ev-paper'),
    status: $('ev-status'),
    progress: $('ev-progress'),
    error: $('ev-error'),
    front: $('ev-front'),
    hv: $('ev-hv'),
    member: $('ev-member'),
    watch: $('ev-watch'),
    offer: $('ev-resume-offer'),
    offerText: $('ev-resume-text'),
    resumeSaved: $('ev-resume-saved'),
    discardSaved: $('ev-discard-saved'),
    exportBtn: $('ev-export'),
    json: $('ev-json'),
    importText: $('ev-import-text'),
    importFile: $('ev-import-file'),
    stats: $('ev-stats'),
  };

  const cores = Math.max(1, Math.min(32, navigator.hardwareConcurrency || 2));
  el.workers.value = String(cores);
  el.workers.max = '32';

  let coordinator = null;
  let status = 'idle';
  let view = null; // what the charts show: {settings, members, hv, history, ...}
  let selected = -1;
  let hits = [];
  let dirty = true;
  let chartFrames = 0;
  let watchCount = 0;
  let saveBroken = false;
  const trained = new Map(); // speeds -> {json, label}

  function setData(k, v) {
    data[k] = String(v);
  }

  const showError = (text) => say(el.error, text);

  function setStatus(s) {
    status = s;
    setData('status', s);
    const active = s === 'running' || s === 'paused' || s === 'starting';
    el.start.disabled = active;
    el.pause.disabled = s !== 'running';
    el.resume.disabled = s !== 'paused';
    el.stop.disabled = !active;
    el.paper.disabled = active;
    for (const k of ['speeds', 'goal', 'input', 'pop', 'gens', 'crossover', 'mutation', 'seed', 'llp', 'importText', 'importFile']) el[k].disabled = active;
    el.pause.hidden = s === 'paused';
    el.resume.hidden = s !== 'paused';
  }

  function caseLabel(s) {
    return `${s.speeds} speeds, true goal G${s.goal}, input set ${s.input}`;
  }

  const capital = (t) => t.charAt(0).toUpperCase() + t.slice(1);

  function describe() {
    if (!view) return 'Not started. Choose a case and press Start.';
    const s = view.settings;
    const invading = view.members.filter((m) => m.f1 < 1000).length;
    const hv = view.hv.length ? view.hv[view.hv.length - 1] : 0;
    const base = `${capital(caseLabel(s))}: generation ${view.generation} of ${s.gens}, ${grouped(view.evaluations)} games; front of ${view.members.length} (${invading} invading), hypervolume ${hv.toFixed(4)}.`;
    switch (status) {
      case 'running':
        return `Evolving. ${base}`;
      case 'paused':
        return `Paused. ${base}`;
      case 'done':
        return `Done in ${view.wallS.toFixed(1)} s (${grouped(view.evaluations / Math.max(view.wallS, 1e-9))} games/s). ${base}`;
      case 'stopped':
        return `Stopped. ${base}`;
      case 'imported':
        return `Imported front. ${base}`;
      case 'restored':
        return `Last finished run (restored). ${base}`;
      default:
        return base;
    }
  }

  function updateText() {
    el.status.textContent = describe();
    if (view) {
      el.progress.max = view.settings.gens;
      el.progress.value = view.generation;
      el.stats.textContent =
        (status === 'running' || status === 'paused'
          ? `${grouped(view.evalsPerS)} games/s on ${view.workers} workers · ${view.wallS.toFixed(1)} s of evaluation`
          : view.wallS
            ? `${view.wallS.toFixed(1)} s of evaluation`
            : '') + (saveBroken ? ' · this run is not saved: the browser’s storage refused it' : '');
      setData('generation', view.generation);
      setData('gens', view.settings.gens);
      setData('evaluations', view.evaluations);
      setData('frontSize', view.members.length);
      setData('wallS', view.wallS);
    }
  }

  function memberLabel(m, k) {
    return m.f1 >= 1000 ? `#${k + 1}: no invasion (penalty)` : `#${k + 1}: m = ${m.f1}, 1/d = ${m.f2.toFixed(4)} (d = ${(1 / m.f2).toFixed(2)})`;
  }

  function fillMembers() {
    const prev = el.member.value;
    el.member.replaceChildren();
    (view ? view.members : []).forEach((m, k) => {
      const o = document.createElement('option');
      o.value = String(k);
      o.textContent = memberLabel(m, k);
      el.member.append(o);
    });
    if (prev && Number(prev) < el.member.options.length) el.member.value = prev;
    el.watch.disabled = el.member.options.length === 0;
  }

  function redraw() {
    if (!dirty) return;
    dirty = false;
    if (view) view.hvDrawn = view.hv.length;
    const fronts = view ? [...view.history, view.members] : [];
    hits = drawFront(el.front, fronts, selected, view ? 'No member invades yet: every game so far ended in a capture or a timeout.' : 'Start a run to see its front.');
    // The clickable points, [x, y, member] in CSS px of the canvas (for the e2e tests).
    el.front.dataset.points = JSON.stringify(hits.map((p) => [Math.round(p.x), Math.round(p.y), p.index]));
    const hv = view ? view.hv : [];
    const gens = view ? view.settings.gens : 10;
    drawLines(el.hv, [{ color: PALETTE.defender, points: hv.map((v, i) => [i + 1, v]) }], [1, Math.max(2, gens)], [0, Math.max(0.1, Math.min(1, Math.max(0, ...hv) * 1.15))], {
      xLabel: 'generation',
      yLabel: 'hypervolume',
      emptyText: 'Normalised hypervolume per generation.',
    });
    chartFrames++;
    setData('chartFrames', chartFrames);
  }

  function frame() {
    redraw();
    requestAnimationFrame(frame);
  }

  function invalidate() {
    dirty = true;
  }

  new ResizeObserver(invalidate).observe(el.front);
  new ResizeObserver(invalidate).observe(el.hv);

  // --- the saved run -----------------------------------------------------------------

  // The saved run's record, checked by the core (checkSavedMeta, src/web/saved.rs), or
  // null when there is none. A damaged or incomplete saved run is discarded with a
  // notice, so the panel starts whatever localStorage holds.
  function readMeta() {
    const ls = storage();
    if (!ls) return null;
    let text = null;
    let parts = 0;
    try {
      text = ls.getItem(KEYS.meta);
      parts = [KEYS.meta, KEYS.checkpoint, KEYS.llp].filter((k) => ls.getItem(k) !== null).length;
    } catch {
      return null; // storage that cannot be read holds no saved run
    }
    if (parts === 0) return null;
    try {
      if (parts < 3) throw new Error('part of it is missing');
      return checkSavedMeta(text);
    } catch (e) {
      discardSaved(e);
      return null;
    }
  }

  function discardSaved(e, key) {
    if (key) {
      try {
        storage().removeItem(key);
      } catch {
        /* nothing more to do */
      }
    } else forgetSaved();
    setData('savedDiscarded', errorText(e));
    showError(`A saved run could not be read and was discarded: ${errorText(e)}`);
  }

  function forgetSaved() {
    const ls = storage();
    if (!ls) return;
    try {
      ls.removeItem(KEYS.checkpoint);
      ls.removeItem(KEYS.llp);
      ls.removeItem(KEYS.meta);
    } catch {
      /* storage that refuses even this holds nothing we can use */
    }
    delete data.savedGeneration;
  }

  function save(m, llp) {
    const ls = storage();
    if (!ls || saveBroken) return;
    try {
      const t = performance.now();
      ls.setItem(KEYS.checkpoint, m.text);
      if (m.generation === 0 || ls.getItem(KEYS.llp) !== llp) ls.setItem(KEYS.llp, llp);
      ls.setItem(KEYS.meta, JSON.stringify({ v: 1, settings: m.settings, generation: m.generation, gens: m.gens, savedAt: Date.now() }));
      const ms = performance.now() - t;
      const saves = (window.__evSaves = window.__evSaves || []);
      if (saves.length < 5000) saves.push([Math.round(t), Math.round(ms), m.text.length]);
      setData('savedGeneration', m.generation);
    } catch (e) {
      saveBroken = true;
      setData('saveRefused', errorText(e));
      forgetSaved();
      el.stats.textContent = `This run is not saved: the browser's storage refused it (${errorText(e)}).`;
    }
  }

  function offerResume() {
    const meta = readMeta();
    if (!meta) {
      el.offer.hidden = true;
      return;
    }
    el.offerText.textContent = `A run was saved at generation ${meta.generation} of ${meta.gens} (${caseLabel(meta.settings)}, population ${meta.settings.pop}, seed ${meta.settings.seed}).`;
    el.offer.hidden = false;
  }

  // --- the coordinator worker --------------------------------------------------------

  let currentLlp = null;

  function coord() {
    if (coordinator) return coordinator;
    coordinator = new Worker(new URL('./coordinator.js', import.meta.url), { type: 'module' });
    coordinator.onmessage = (e) => {
      const t = performance.now();
      onMessage(e.data);
      // The slowest handling of each message type, ms (e2e diagnostics).
      const ms = performance.now() - t;
      const slow = (window.__evMsgSlow = window.__evMsgSlow || {});
      if (!(slow[e.data.type] >= ms)) slow[e.data.type] = Math.round(ms * 10) / 10;
    };
    coordinator.onerror = (e) => {
      e.preventDefault();
      fatal(`The evolve worker failed: ${e.message || 'its script could not run'}`);
      coordinator = null;
    };
    return coordinator;
  }

  // A failure of the machinery (not of the visitor's input): on the panel and in the
  // page's error record (www/errors.js).
  function fatal(text) {
    showError(text);
    reportError(text);
    setStatus('failed');
  }

  function sameFront(a, b) {
    return a.length === b.length && a.every((x, i) => x.f1 === b[i].f1 && x.f2 === b[i].f2);
  }

  function newView(settings) {
    return { settings, members: [], hv: [], history: [], generation: 0, evaluations: 0, evalsPerS: 0, wallS: 0, workers: 0 };
  }

  function onMessage(m) {
    switch (m.type) {
      case 'ready':
        break;
      case 'started':
        view = newView(m.settings);
        view.generation = m.generation;
        selected = -1;
        fillForm(m.settings);
        setStatus('running');
        setData('startedMs', performance.now().toFixed(0));
        delete data.doneMs;
        break;
      case 'progress':
        if (!view) break;
        // An earlier front joins the fading history when the front changed.
        if (view.members.length && m.generation !== view.generation && !sameFront(view.members, m.front)) {
          view.history.push(view.members.map((x) => ({ f1: x.f1, f2: x.f2 })));
          if (view.history.length > HISTORY) view.history.shift();
        }
        const changed = !sameFront(view.members, m.front) || view.members.some((x, i) => x.genes !== m.front[i].genes);
        Object.assign(view, {
          members: m.front,
          hv: Array.from(m.hypervolume),
          generation: m.generation,
          evaluations: m.evaluations,
          evalsPerS: m.evalsPerS,
          wallS: m.wallS,
          workers: m.workers,
        });
        setData('workers', m.workers);
        if (changed) {
          fillMembers();
          invalidate();
        }
        if (m.hypervolume.length !== view.hvDrawn) invalidate();
        break;
      case 'status':
        setStatus(m.status);
        if (view) view.evaluations = m.evaluations;
        if (m.status === 'stopped') {
          forgetSaved();
          offerResume();
        }
        break;
      case 'checkpoint':
        if (status === 'running' || status === 'paused') save(m, currentLlp);
        break;
      case 'done': {
        setStatus('done');
        setData('doneMs', performance.now().toFixed(0));
        forgetSaved();
        const ls = storage();
        try {
          if (ls) ls.setItem(KEYS.front, m.json);
        } catch {
          /* the front is still on screen and exportable */
        }
        el.json.value = m.json;
        break;
      }
      case 'exported':
        el.json.value = m.json;
        download(m.json, exportName());
        break;
      case 'imported': {
        const f = m.front;
        view = newView(f.settings);
        Object.assign(view, { members: f.members, hv: f.hypervolume, generation: f.hypervolume.length, evaluations: f.evaluations, wallS: f.wallS });
        selected = -1;
        fillForm(f.settings);
        fillMembers();
        setStatus(m.restored ? 'restored' : 'imported');
        showError('');
        invalidate();
        break;
      }
      case 'import-error':
        if (m.restored) discardSaved(m.message, KEYS.front);
        else showError(`Import failed: ${m.message}`);
        break;
      case 'error':
        if (m.saved) {
          discardSaved(m.message);
          setStatus(view ? 'stopped' : 'idle');
        } else if (m.user) {
          showError(m.message);
          setStatus(view ? 'stopped' : 'idle');
        } else fatal(m.message);
        break;
      default:
        break;
    }
    updateText();
  }

  function fillForm(s) {
    el.speeds.value = s.speeds;
    el.goal.value = String(s.goal);
    el.input.value = String(s.input);
    el.pop.value = String(s.pop);
    el.gens.value = String(s.gens);
    el.crossover.value = String(s.crossover);
    el.mutation.value = String(s.mutation);
    el.seed.value = String(s.seed);
  }

  function readForm({ limits }) {
    const int = (input, name, lo, hi) => {
      const v = Number(input.value);
      if (!Number.isInteger(v) || v < lo || v > hi) throw new Error(`${name} must be a whole number from ${lo} to ${hi}.`);
      return v;
    };
    const prob = (input, name) => {
      const v = Number(input.value);
      const { min, max } = limits.probability;
      if (input.value.trim() === '' || !(v >= min && v <= max)) throw new Error(`${name} must be a probability from ${min} to ${max}.`);
      return v;
    };
    const seed = el.seed.value.trim();
    if (!/^\d{1,20}$/.test(seed)) throw new Error('Seed must be a whole number (0 or more).');
    return {
      speeds: el.speeds.value,
      goal: Number(el.goal.value),
      input: Number(el.input.value),
      pop: int(el.pop, 'Population', limits.pop.min, limits.pop.max),
      gens: int(el.gens, 'Generations', limits.gens.min, limits.gens.max),
      crossover: prob(el.crossover, 'Crossover probability'),
      mutation: prob(el.mutation, 'Mutation probability'),
      seed,
    };
  }

  function workers() {
    const n = Number(el.workers.value);
    return Number.isInteger(n) && n >= 1 ? Math.min(32, n) : cores;
  }

  async function llpFor(speeds) {
    if (el.llp.value === 'trained') {
      const t = trained.get(speeds);
      if (!t) throw new Error(`No trained rule base for ${speeds} speeds in this page: train one below, or choose the shipped one.`);
      return t.json;
    }
    return shippedLlp(speeds);
  }

  async function onStart() {
    showError('');
    let settings;
    try {
      settings = readForm(await rules());
    } catch (e) {
      showError(errorText(e));
      return;
    }
    setStatus('starting');
    try {
      currentLlp = await llpFor(settings.speeds);
    } catch (e) {
      showError(`Cannot start: ${errorText(e)}`);
      setStatus(view ? 'stopped' : 'idle');
      return;
    }
    saveBroken = false;
    forgetSaved();
    el.offer.hidden = true;
    coord().postMessage({ type: 'start', settings, llp: currentLlp, workers: workers() });
  }

  function onResumeSaved() {
    const ls = storage();
    const meta = readMeta();
    if (!ls || !meta) {
      el.offer.hidden = true;
      return;
    }
    showError('');
    el.offer.hidden = true;
    currentLlp = ls.getItem(KEYS.llp);
    saveBroken = false;
    setStatus('starting');
    coord().postMessage({ type: 'resume-saved', checkpoint: ls.getItem(KEYS.checkpoint), llp: currentLlp, workers: workers() });
  }

  function exportName() {
    const s = view ? view.settings : null;
    return s ? `front-${s.speeds}-g${s.goal}-i${s.input}-seed${s.seed}.json` : 'front.json';
  }

  function download(text, name) {
    const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
    const a = document.createElement('a');
    a.href = url;
    a.download = name;
    a.hidden = true;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  }

  function importText(text, restored) {
    coord().postMessage({ type: 'import', text, restored: !!restored });
  }

  // --- watching a member ---------------------------------------------------------------

  function watch(k) {
    if (!view || !view.members[k]) return;
    const m = view.members[k];
    const s = view.settings;
    selected = k;
    el.member.value = String(k);
    invalidate();
    const label =
      m.f1 >= 1000
        ? `Evolved HLP (no invasion), ${caseLabel(s)}, seed ${s.seed}`
        : `Evolved HLP: m = ${m.f1}, 1/d = ${m.f2.toFixed(4)}; ${caseLabel(s)}, seed ${s.seed}, generation ${view.generation}`;
    const detail = { speeds: s.speeds, goal: s.goal, input: s.input, genes: m.genes, label, objectives: [m.f1, m.f2] };
    watchCount++;
    setData('watchCount', watchCount);
    window.dispatchEvent(new CustomEvent('feint:watch', { detail }));
  }

  el.front.addEventListener('click', (e) => {
    const r = el.front.getBoundingClientRect();
    const p = hit(hits, e.clientX - r.left, e.clientY - r.top, 14);
    if (p) watch(p.index);
  });
  el.front.addEventListener('pointermove', (e) => {
    const r = el.front.getBoundingClientRect();
    el.front.style.cursor = hit(hits, e.clientX - r.left, e.clientY - r.top, 14) ? 'pointer' : '';
  });
  el.watch.addEventListener('click', () => watch(Number(el.member.value)));
  el.member.addEventListener('change', () => {
    selected = Number(el.member.value);
    invalidate();
  });

  // --- controls ----------------------------------------------------------------------

  el.start.addEventListener('click', () => {
    const t = performance.now();
    onStart();
    const slow = (window.__evMsgSlow = window.__evMsgSlow || {});
    slow.startClick = Math.round((performance.now() - t) * 10) / 10;
  });
  el.pause.addEventListener('click', () => coordinator && coordinator.postMessage({ type: 'pause' }));
  el.resume.addEventListener('click', () => coordinator && coordinator.postMessage({ type: 'resume' }));
  el.stop.addEventListener('click', () => coordinator && coordinator.postMessage({ type: 'stop' }));
  el.paper.addEventListener('click', () =>
    rules().then(({ paper }) => {
      el.pop.value = String(paper.pop);
      el.gens.value = String(paper.gens);
      el.crossover.value = String(paper.crossover);
      el.mutation.value = String(paper.mutation);
    }, (e) => showError(errorText(e)))
  );
  el.workers.addEventListener('change', () => {
    el.workers.value = String(workers());
    if (coordinator) coordinator.postMessage({ type: 'workers', n: workers() });
  });
  el.resumeSaved.addEventListener('click', onResumeSaved);
  el.discardSaved.addEventListener('click', () => {
    forgetSaved();
    offerResume();
  });
  el.exportBtn.addEventListener('click', () => {
    showError('');
    coord().postMessage({ type: 'export' });
  });
  el.importText.addEventListener('click', () => {
    showError('');
    importText(el.json.value, false);
  });
  el.importFile.addEventListener('change', async () => {
    const f = el.importFile.files && el.importFile.files[0];
    if (!f) return;
    showError('');
    try {
      const text = await f.text();
      el.json.value = text;
      importText(text, false);
    } catch (e) {
      showError(`Import failed: could not read ${f.name} (${errorText(e)}).`);
    }
    el.importFile.value = '';
  });

  // A trained rule base (train.js, or any other mode) becomes the run's LLP option.
  window.addEventListener('feint:llp', (e) => {
    const d = e.detail || {};
    if (typeof d.json !== 'string' || typeof d.speeds !== 'string') return;
    trained.set(d.speeds, { json: d.json, label: d.label || 'trained' });
    let opt = el.llp.querySelector('option[value="trained"]');
    if (!opt) {
      opt = document.createElement('option');
      opt.value = 'trained';
      el.llp.append(opt);
    }
    const names = [...trained.entries()].map(([s, t]) => `${s}: ${t.label}`).join('; ');
    opt.textContent = `trained in this page (${names})`;
    if (status !== 'running' && status !== 'paused' && status !== 'starting') {
      el.llp.value = 'trained';
      el.speeds.value = d.speeds;
    }
  });

  setStatus('idle');
  updateText();
  offerResume();
  // The last finished run's front, if one was kept, is shown again (through the core's
  // parser, like any import).
  const ls = storage();
  const kept = ls && !readMeta() ? ls.getItem(KEYS.front) : null;
  if (kept) importText(kept, true);
  requestAnimationFrame(frame);
}

// The browser half of `cargo xtask bench-web` (xtask/src/bench_web.rs): the `feint bench`
// workload in one pool worker, timed there. Resolves to what `feint bench --json` prints
// (game_steps_per_s, min/max, mean_steps_per_game, workload).
window.feintBenchWeb = async function feintBenchWeb(opts = {}) {
  const steps = opts.steps ?? 2_000_000;
  const repeats = opts.repeats ?? 7;
  let llp = null;
  try {
    llp = await shippedLlp('equal');
  } catch {
    llp = null; // without the shipped LLPs, `feint bench` uses pseudo-random ones too
  }
  const w = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  try {
    return await new Promise((resolve, reject) => {
      w.onerror = (e) => reject(new Error(e.message || 'the bench worker failed'));
      w.onmessage = (e) => {
        const m = e.data;
        if (m.type === 'ready') w.postMessage({ type: 'bench', llp, steps, repeats });
        else if (m.type === 'bench') resolve(m);
        else if (m.type === 'error') reject(new Error(m.message));
      };
    });
  } finally {
    w.terminate();
  }
};

// The panels wait for the core: their selects are filled from it (www/lib/core.js).
loadCore().then(
  (info) => {
    fillScenarioSelects(info);
    try {
      start();
    } catch (e) {
      reportError(`The evolve panel failed to start: ${errorText(e)}`);
    }
    try {
      startTrainPanel(info);
    } catch (e) {
      reportError(`The train panel failed to start: ${errorText(e)}`);
    }
  },
  // main.js says that the core could not load.
  () => undefined
);
