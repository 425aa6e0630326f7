// The evolve coordinator: a worker that owns the NSGA-II run (WebEvolve, src/web/evolve.rs)
// and the worker pool (pool.js). It asks for a generation, has the pool evaluate it,
// tells the objectives back, and reports to the page (evolve.js). The page's main thread
// only draws; nothing here runs on it.
//
// Messages in (from evolve.js):
//   {type: 'start', settings: {speeds, goal, input, pop, gens, crossover, mutation, seed}, llp, workers}
//   {type: 'resume-saved', checkpoint, llp, workers}
//   {type: 'pause'} {type: 'resume'} {type: 'stop'} {type: 'workers', n}
//   {type: 'export'} {type: 'import', text, restored}
// Messages out:
//   {type: 'ready'}
//   {type: 'started', settings, generation, resumed}
//   {type: 'progress', generation, gens, evaluations, evalsPerS, hypervolume, front, wallS, workers}
//   {type: 'status', status: 'running' | 'paused' | 'stopped', evaluations}
//   {type: 'checkpoint', text, generation, gens, settings, ms}
//   {type: 'done', json, wallS, generation, evaluations, profile} (profile: newProfile())
//   {type: 'exported', json} {type: 'imported', front, restored} {type: 'import-error', message, restored}
//   {type: 'error', message, user, saved} (saved: the saved run could not be resumed)

import init, { WebEvolve, checkFront, fieldInfo } from '../pkg/feint_lab.js';
import { Pool } from './pool.js';
import { errorText as errorMessage } from '../lib/dom.js';

const post = (m, transfer) => self.postMessage(m, transfer || []);

let pool = null;
let GENES = 0; // genes per genome, from the core once it is loaded
let run = null; // the current run: {ev, status, pausedAt, pausedMs, ...}
let lastFront = null; // the front of the last finished, stopped or imported run (JSON)

// Progress reaches the page at most this often (and at every pause, stop and end).
const PROGRESS_MS = 80;
// Checkpoints cost at most this share of the run's time (at population 1000 one takes
// some 10-40 ms here), and the page's main thread, which writes them to localStorage,
// gets at most CHECKPOINT_CHARS_PER_MS of them (690 KB at population 1000: one every
// 1.4 s; a small run saves about every generation).
const CHECKPOINT_SHARE = 0.05;
const CHECKPOINT_CHARS_PER_MS = 500;

function ensurePool(workers) {
  if (!pool) {
    pool = new Pool(GENES, (text) => fail(text));
  }
  pool.resize(workers);
}

function fail(text) {
  const r = run;
  if (r) {
    r.status = 'failed';
    run = null;
    lastFront = r.ev.frontJson();
    r.ev.free();
  }
  if (pool) pool.cancel();
  post({ type: 'error', message: text });
}

function progress(r, force) {
  const now = performance.now();
  if (!force && now - r.lastProgress < PROGRESS_MS) return;
  r.lastProgress = now;
  post({
    type: 'progress',
    generation: r.ev.generation,
    gens: r.ev.generations,
    evaluations: r.ev.evaluations + (pool ? pool.progress : 0),
    evalsPerS: r.evalsPerS,
    hypervolume: r.ev.hypervolume(),
    front: r.ev.front(),
    wallS: r.ev.wallS,
    workers: pool ? pool.size : 0,
    status: r.status,
  });
}

function checkpoint(r, force) {
  const now = performance.now();
  if (!force && now - r.lastSave < Math.max(r.saveMs / CHECKPOINT_SHARE, r.saveChars / CHECKPOINT_CHARS_PER_MS)) return;
  const t = performance.now();
  const text = r.ev.checkpoint();
  r.saveMs = performance.now() - t;
  r.saveChars = text.length;
  r.lastSave = performance.now();
  r.saves++;
  post({ type: 'checkpoint', text, generation: r.ev.generation, gens: r.ev.generations, settings: r.settings, ms: r.saveMs });
}

// Where a generation's time goes in this worker, summed over the run (ms): asking the
// optimiser, the pool's evaluation (and of it, the workers' own evaluation time and the
// generation's slowest worker), telling, the progress messages and the checkpoints. The
// page shows none of it; `cargo xtask bench-web` prints it.
function newProfile() {
  return { generations: 0, ask: 0, evaluate: 0, workerEval: 0, slowestWorker: 0, tell: 0, progress: 0, checkpoint: 0, checkpoints: 0 };
}

async function loop(r) {
  const prof = r.profile;
  while (run === r && !r.ev.isDone) {
    const t0 = performance.now();
    r.pausedMs = 0;
    const genes = r.ev.ask();
    const t1 = performance.now();
    const n = genes.length / GENES;
    let objectives;
    try {
      objectives = await pool.evaluate(genes, n);
    } catch (e) {
      if (run === r) fail(`The evolve run stopped: ${errorMessage(e)}`);
      return;
    }
    if (run !== r || objectives === null) return; // stopped, or replaced by another run
    const t2 = performance.now();
    const dt = Math.max(0, t2 - t0 - r.pausedMs) / 1000;
    r.ev.tell(objectives, dt);
    const t3 = performance.now();
    r.evalsPerS = dt > 0 ? n / dt : 0;
    progress(r, r.ev.isDone);
    const t4 = performance.now();
    const saves = r.saves;
    if (!r.ev.isDone) checkpoint(r, false);
    const t5 = performance.now();
    prof.generations++;
    prof.ask += t1 - t0;
    prof.evaluate += t2 - t1;
    prof.workerEval += pool.lastJob.workerMs;
    prof.slowestWorker += pool.lastJob.slowestMs;
    prof.tell += t3 - t2;
    prof.progress += t4 - t3;
    prof.checkpoint += t5 - t4;
    prof.checkpoints += r.saves - saves;
  }
  if (run !== r) return;
  r.status = 'done';
  progress(r, true);
  lastFront = r.ev.frontJson();
  post({ type: 'done', json: lastFront, wallS: r.ev.wallS, generation: r.ev.generation, evaluations: r.ev.evaluations, profile: { ...r.profile, workers: pool.size } });
  run = null;
  r.ev.free();
}

function begin(ev, llp, workers, resumed) {
  if (run) stop(false);
  const settings = ev.settings();
  const r = { ev, settings, status: 'running', lastProgress: 0, lastSave: performance.now(), saveMs: 0, saveChars: 0, saves: 0, evalsPerS: 0, pausedMs: 0, pausedAt: 0, profile: newProfile() };
  run = r;
  ensurePool(workers);
  pool.resume();
  pool.configure({ llp, goal: settings.goal, input: settings.input });
  post({ type: 'started', settings, generation: ev.generation, resumed });
  post({ type: 'status', status: 'running', evaluations: ev.evaluations });
  progress(r, true);
  // Save at once, so that a reload right after the start can resume.
  checkpoint(r, true);
  loop(r);
}

function stop(notify) {
  const r = run;
  if (!r) return;
  r.status = 'stopped';
  run = null;
  if (pool) {
    pool.cancel();
    pool.resume();
  }
  lastFront = r.ev.frontJson();
  if (notify) {
    progress(r, true);
    post({ type: 'status', status: 'stopped', evaluations: r.ev.evaluations, json: lastFront });
  }
  r.ev.free();
}

const handlers = {
  start(m) {
    const s = m.settings;
    let ev;
    try {
      ev = new WebEvolve(s, m.llp);
    } catch (e) {
      post({ type: 'error', message: `Cannot start: ${errorMessage(e)}`, user: true });
      return;
    }
    begin(ev, m.llp, m.workers, false);
  },
  'resume-saved'(m) {
    let ev;
    try {
      ev = WebEvolve.fromCheckpoint(m.checkpoint, m.llp);
    } catch (e) {
      // The saved run is damaged (the core held it to its settings): the page discards it.
      post({ type: 'error', message: errorMessage(e), user: true, saved: true });
      return;
    }
    begin(ev, m.llp, m.workers, true);
  },
  async pause() {
    const r = run;
    if (!r || r.status !== 'running') return;
    r.status = 'paused';
    r.pausedAt = performance.now();
    pool.pause();
    // Evaluation has stopped once the chunks in flight are back.
    await pool.idle();
    if (run !== r || r.status !== 'paused') return;
    checkpoint(r, true);
    progress(r, true);
    post({ type: 'status', status: 'paused', evaluations: r.ev.evaluations + pool.progress });
  },
  resume() {
    const r = run;
    if (!r || r.status !== 'paused') return;
    r.status = 'running';
    r.pausedMs += performance.now() - r.pausedAt;
    pool.resume();
    post({ type: 'status', status: 'running', evaluations: r.ev.evaluations + pool.progress });
  },
  stop() {
    stop(true);
  },
  workers(m) {
    ensurePool(m.n);
    if (run) progress(run, true);
  },
  export() {
    if (run) post({ type: 'exported', json: run.ev.frontJson() });
    else if (lastFront) post({ type: 'exported', json: lastFront });
    else post({ type: 'import-error', message: 'There is no front to export yet: start a run or import a file.' });
  },
  import(m) {
    try {
      const front = checkFront(m.text);
      lastFront = front.json;
      post({ type: 'imported', front, restored: !!m.restored });
    } catch (e) {
      post({ type: 'import-error', message: errorMessage(e), restored: !!m.restored });
    }
  },
};

const loaded = init().then(
  () => {
    GENES = fieldInfo().genes;
    if (pool) pool.genes = GENES;
    post({ type: 'ready' });
    return true;
  },
  (e) => {
    post({ type: 'error', message: `The evolve worker could not load the WebAssembly core: ${errorMessage(e)}` });
    return false;
  }
);

self.onmessage = async (e) => {
  const m = e.data;
  if (m.type === 'workers') {
    // At once, before this worker's own wasm is there: the pool's workers load theirs
    // meanwhile (evolve.js sends it first when a run starts).
    handlers.workers(m);
    return;
  }
  if (!(await loaded)) return;
  const h = handlers[m.type];
  if (!h) {
    post({ type: 'error', message: `evolve worker: unknown message ${JSON.stringify(m.type)}` });
    return;
  }
  try {
    await h(m);
  } catch (err) {
    fail(`The evolve worker failed: ${errorMessage(err)}`);
  }
};
