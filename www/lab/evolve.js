// Evolve mode: NSGA-II on one deception case, live in the page. The run lives in
// a coordinator worker (coordinator.js) that drives a pool of evaluation workers
// (pool.js, worker.js); this module, on the main thread, only reads the controls, draws
// the charts, keeps the run in localStorage and talks to the other modes through events.
// It also starts the train panel (train.js).
//
// Events (window, CustomEvent) — the contract with the other modes, also in docs/PLAYGROUND.md:
//   'feint:watch'  dispatched when a front member is clicked (or "Watch" pressed):
//                  detail = {speeds, goal, input, genes, label, objectives}
//                  with genes the 644-character packed string of the feint-front format;
//                  the playground's watch mode replays that member.
//   'feint:llp'    listened for (train.js dispatches it): detail = {speeds, json, label},
//                  json a feint-llp file; it becomes selectable as the run's LLP.
//   'feint:evolve' listened for (the chapter on evolution, www/learn/evolution.js):
//                  detail = {speeds, goal, input, pop, gens, seed}: fill the form, start.
//   'feint:front'  dispatched whenever the run's front or status changes: detail =
//                  {status, generation, gens, settings, members: [{f1, f2, genes}]}.
//
// Contract with the e2e tests (xtask/src/e2e/evolve_tests.rs), on #evolve-panel's dataset:
//   status          idle | starting | running | paused | done | stopped | imported | failed
//   generation, gens, evaluations, frontSize, workers, savedGeneration (last checkpoint kept)
//   chartFrames     front-chart redraws; watchCount  feint:watch events dispatched
//   wallS           the run's wall time (sum of generation times), startedMs / doneMs
//                   (performance.now() at Start and at the end)
// and ids in index.html (section #evolve-panel): ev-*. On window.__feint
// (www/lib/hooks.js): evolveSaves, the checkpoint writes [performance.now(), ms taken,
// characters] (cargo xtask bench-web); evolveSlowest, the slowest handling of each
// coordinator message type, ms; evolveProfile, where the last run's time went.
//
// localStorage (a run survives a reload): saved.js. The panel's parts: display.js (status
// line, member select, charts), form.js (the settings), watch.js (a member sent to the
// playground), saved.js, bench.js (the browser half of `cargo xtask bench-web`); this
// file wires them and talks to the coordinator.

import { startTrainPanel } from './train.js';
import { createDisplay } from './display.js';
import { createWatch } from './watch.js';
import { formRules, readForm, fillForm, fillPaper, createLlpChoice } from './form.js';
import { createSaved, KEYS } from './saved.js';
import './bench.js';
import { $, errorText, showError as say, reportError, download } from '../lib/dom.js';
import { fillScenarioSelects } from '../lib/core.js';
import { hooks } from '../lib/hooks.js';

// How many earlier fronts fade behind the current one.
const HISTORY = 8;

function start() {
  const panel = $('evolve-panel');
  const data = panel.dataset;
  // Every ev-* element, by its id in camel case (ev-resume-saved: el.resumeSaved).
  const ids = [
    'speeds', 'goal', 'input', 'pop', 'gens', 'crossover', 'mutation', 'seed', 'workers', 'llp',
    'start', 'pause', 'resume', 'stop', 'paper', 'status', 'progress', 'error', 'front', 'hv',
    'member', 'watch', 'resume-saved', 'discard-saved', 'json', 'import-text', 'import-file',
    'stats',
  ];
  const el = Object.fromEntries(ids.map((id) => [id.replace(/-(\w)/g, (_, c) => c.toUpperCase()), $(`ev-${id}`)]));
  Object.assign(el, { offer: $('ev-resume-offer'), offerText: $('ev-resume-text'), exportBtn: $('ev-export') });

  const cores = Math.max(1, Math.min(32, navigator.hardwareConcurrency || 2));
  el.workers.value = String(cores);
  el.workers.max = '32';

  let coordinator = null;
  // The panel's one state: what display.js shows.
  const ui = { status: 'idle', view: null, selected: -1, dirty: true };

  const showError = (text) => say(el.error, text);
  const saved = createSaved(el, data, showError);
  const display = createDisplay(el, data, ui, saved.isBroken);
  // The paper's preset and the bounds of a run, from the core (runRules, src/web/rules.rs).
  const rules = formRules(el);
  // A trained rule base (train.js, or any other mode) becomes the run's LLP option.
  const llpFor = createLlpChoice(el, () => ['running', 'paused', 'starting'].includes(ui.status));
  const invalidate = () => {
    ui.dirty = true;
  };

  function setStatus(s) {
    ui.status = s;
    data.status = s;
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

  function frame() {
    display.redraw();
    requestAnimationFrame(frame);
  }

  new ResizeObserver(invalidate).observe(el.front);
  new ResizeObserver(invalidate).observe(el.hv);

  // --- the coordinator worker --------------------------------------------------------

  let currentLlp = null;

  function coord() {
    if (coordinator) return coordinator;
    // From www/ down, so that it also holds from dist's bundle (xtask/src/bundle.rs).
    coordinator = new Worker(new URL('../lab/coordinator.js', import.meta.url), { type: 'module' });
    coordinator.onmessage = (e) => {
      const t = performance.now();
      onMessage(e.data);
      // The slowest handling of each message type, ms (e2e diagnostics).
      const ms = performance.now() - t;
      const slow = (hooks.evolveSlowest = hooks.evolveSlowest || {});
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
        ui.view = newView(m.settings);
        ui.view.generation = m.generation;
        ui.selected = -1;
        fillForm(el, m.settings);
        setStatus('running');
        data.startedMs = performance.now().toFixed(0);
        delete data.doneMs;
        break;
      case 'progress': {
        const view = ui.view;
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
        data.workers = String(m.workers);
        if (changed) {
          display.fillMembers();
          invalidate();
        }
        if (m.hypervolume.length !== view.hvDrawn) invalidate();
        break;
      }
      case 'status':
        setStatus(m.status);
        if (ui.view) ui.view.evaluations = m.evaluations;
        if (m.status === 'stopped') {
          saved.forget();
          saved.offer();
        }
        break;
      case 'checkpoint':
        if (ui.status === 'running' || ui.status === 'paused') saved.save(m, currentLlp);
        break;
      case 'done': {
        setStatus('done');
        data.doneMs = performance.now().toFixed(0);
        hooks.evolveProfile = m.profile;
        saved.forget();
        saved.keepFront(m.json);
        el.json.value = m.json;
        break;
      }
      case 'exported':
        el.json.value = m.json;
        download(m.json, exportName());
        break;
      case 'imported': {
        const f = m.front;
        ui.view = newView(f.settings);
        Object.assign(ui.view, { members: f.members, hv: f.hypervolume, generation: f.hypervolume.length, evaluations: f.evaluations, wallS: f.wallS });
        ui.selected = -1;
        fillForm(el, f.settings);
        display.fillMembers();
        setStatus(m.restored ? 'restored' : 'imported');
        showError('');
        invalidate();
        break;
      }
      case 'import-error':
        if (m.restored) saved.discard(m.message, KEYS.front);
        else showError(`Import failed: ${m.message}`);
        break;
      case 'error':
        if (m.saved) {
          saved.discard(m.message);
          setStatus(ui.view ? 'stopped' : 'idle');
        } else if (m.user) {
          showError(m.message);
          setStatus(ui.view ? 'stopped' : 'idle');
        } else fatal(m.message);
        break;
      default:
        break;
    }
    display.updateText();
    if (ui.view && m.type !== 'checkpoint') {
      const v = ui.view;
      window.dispatchEvent(new CustomEvent('feint:front', { detail: { status: ui.status, generation: v.generation, gens: v.settings.gens, settings: v.settings, members: v.members } }));
    }
  }

  function workers() {
    const n = Number(el.workers.value);
    return Number.isInteger(n) && n >= 1 ? Math.min(32, n) : cores;
  }

  async function onStart() {
    showError('');
    let settings;
    try {
      settings = readForm(el, rules);
    } catch (e) {
      showError(errorText(e));
      return;
    }
    setStatus('starting');
    // The coordinator and its pool load their wasm while the LLP file is read.
    coord().postMessage({ type: 'workers', n: workers() });
    try {
      currentLlp = await llpFor(settings.speeds);
    } catch (e) {
      showError(`Cannot start: ${errorText(e)}`);
      setStatus(ui.view ? 'stopped' : 'idle');
      return;
    }
    saved.begin();
    saved.forget();
    el.offer.hidden = true;
    coord().postMessage({ type: 'start', settings, llp: currentLlp, workers: workers() });
  }

  function onResumeSaved() {
    const run = saved.resumable();
    el.offer.hidden = true;
    if (!run) return;
    showError('');
    currentLlp = run.llp;
    saved.begin();
    setStatus('starting');
    coord().postMessage({ type: 'workers', n: workers() });
    coord().postMessage({ type: 'resume-saved', checkpoint: run.checkpoint, llp: currentLlp, workers: workers() });
  }

  function exportName() {
    const s = ui.view ? ui.view.settings : null;
    return s ? `front-${s.speeds}-g${s.goal}-i${s.input}-seed${s.seed}.json` : 'front.json';
  }

  function importText(text, restored) {
    coord().postMessage({ type: 'import', text, restored: !!restored });
  }

  createWatch(el, data, ui, { hits: () => display.hits(), invalidate });

  // --- controls ----------------------------------------------------------------------

  el.start.addEventListener('click', () => {
    const t = performance.now();
    onStart();
    const slow = (hooks.evolveSlowest = hooks.evolveSlowest || {});
    slow.startClick = Math.round((performance.now() - t) * 10) / 10;
  });
  el.pause.addEventListener('click', () => coordinator && coordinator.postMessage({ type: 'pause' }));
  el.resume.addEventListener('click', () => coordinator && coordinator.postMessage({ type: 'resume' }));
  el.stop.addEventListener('click', () => coordinator && coordinator.postMessage({ type: 'stop' }));
  el.paper.addEventListener('click', () => fillPaper(el, rules));
  el.workers.addEventListener('change', () => {
    el.workers.value = String(workers());
    if (coordinator) coordinator.postMessage({ type: 'workers', n: workers() });
  });
  el.resumeSaved.addEventListener('click', onResumeSaved);
  window.addEventListener('feint:evolve', (e) => {
    const d = e.detail || {};
    if (['running', 'paused', 'starting'].includes(ui.status)) {
      window.dispatchEvent(new CustomEvent('feint:front', { detail: { status: 'busy', generation: ui.view ? ui.view.generation : 0, gens: Number(el.gens.value), settings: ui.view ? ui.view.settings : d, members: ui.view ? ui.view.members : [] } }));
      return;
    }
    const set = { speeds: d.speeds, goal: d.goal, input: d.input, pop: d.pop, gens: d.gens, seed: d.seed };
    for (const [k, v] of Object.entries(set)) if (v !== undefined) el[k].value = String(v);
    onStart();
  });
  el.discardSaved.addEventListener('click', () => {
    saved.forget();
    saved.offer();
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


  setStatus('idle');
  display.updateText();
  saved.offer();
  // The last finished run's front, if one was kept, is shown again (through the core's
  // parser, like any import).
  const kept = saved.keptFront();
  if (kept) importText(kept, true);
  requestAnimationFrame(frame);
}

/** Start the evolve and train panels (www/main.js calls it once the core is loaded). */
export function startPanels(info) {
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
}
