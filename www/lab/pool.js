// The worker pool: module workers (worker.js), one wasm instance each, that evaluate
// slices of a generation's genomes. Used by the coordinator worker (coordinator.js).
//
// Determinism: a generation is cut into chunks handed to whichever worker is free, and
// every chunk's objectives are written back at its own index, so the result is the same
// whatever the number of workers, their speed or the order they finish in.
//
// Speed: each worker holds up to DEPTH chunks, so it starts its next chunk as soon as it
// posts a result instead of waiting for this worker's reply; the chunks shrink as the
// generation runs out (a share of what is left), so the workers finish it together.
//
// Coupling with src/web/evolve.rs: genomes are `genes` bytes each (the core's gene count,
// fieldInfo().genes), row-major; objectives OBJECTIVES values each (WebEvolve::ask /
// WebEvaluator::evaluate / WebEvolve::tell).

export const OBJECTIVES = 2;
export const MAX_WORKERS = 32;
// Chunks queued per worker, and the smallest chunk (two batches of the lanes engine's
// eight games) handed out.
const DEPTH = 2;
const MIN_CHUNK = 16;

export class Pool {
  // `genes` is the length of one genome. onFatal(message) is called once per failure that
  // stops the pool's current work (a worker that cannot load the wasm, an exception in a
  // worker, a worker that crashed).
  constructor(genes, onFatal) {
    this.genes = genes;
    // From www/ down, so that it also holds from dist's bundle (xtask/src/bundle.rs).
    this.url = new URL('../lab/worker.js', import.meta.url);
    this.slots = [];
    this.config = null; // {llp, goal, input}: what every worker must evaluate
    this.configVersion = 0;
    this.job = null;
    this.jobId = 0;
    this.paused = false;
    this.onFatal = onFatal;
    this.idleWaiters = [];
    this.nextSlotId = 1;
    // The last finished generation: the workers' own evaluation time summed, and the
    // busiest worker's (ms), as the workers measured them.
    this.lastJob = { workerMs: 0, slowestMs: 0 };
  }

  get size() {
    return this.slots.filter((s) => !s.retiring).length;
  }

  // Genomes evaluated so far in the current generation.
  get progress() {
    return this.job ? this.job.done : 0;
  }

  get inFlight() {
    return this.slots.filter(busy).length;
  }

  // Grow or shrink to n workers. New workers load the wasm and post 'ready' before they
  // get work; a worker that is busy is retired after its chunk.
  resize(n) {
    n = Math.max(1, Math.min(MAX_WORKERS, Math.floor(n) || 1));
    const live = this.slots.filter((s) => !s.retiring);
    for (let k = live.length; k < n; k++) this.spawn();
    for (const s of live.slice(n)) {
      s.retiring = true;
      if (!busy(s)) this.retire(s);
    }
  }

  spawn() {
    const slot = {
      id: this.nextSlotId++,
      worker: new Worker(this.url, { type: 'module' }),
      ready: false,
      configured: -1,
      configuring: false,
      retiring: false,
      chunks: [], // {jobId, start, count} handed to it, in the order it evaluates them
    };
    slot.worker.onmessage = (e) => this.onMessage(slot, e.data);
    slot.worker.onerror = (e) => {
      e.preventDefault();
      this.fail(slot, `pool worker ${slot.id} failed: ${e.message || 'the worker script could not run'}`);
    };
    slot.worker.onmessageerror = () => this.fail(slot, `pool worker ${slot.id} sent a message that could not be read`);
    this.slots.push(slot);
  }

  retire(slot) {
    slot.worker.terminate();
    this.slots = this.slots.filter((s) => s !== slot);
  }

  fail(slot, text) {
    this.retire(slot);
    const job = this.job;
    this.job = null;
    if (job) job.reject(new Error(text));
    else if (this.onFatal) this.onFatal(text);
    this.notifyIdle();
  }

  // What every worker evaluates from now on (the case of the run).
  configure(config) {
    this.config = config;
    this.configVersion++;
    for (const s of this.slots) this.sendConfig(s);
  }

  sendConfig(slot) {
    if (!slot.ready || !this.config || slot.configured === this.configVersion || busy(slot)) return;
    slot.configuring = true;
    slot.worker.postMessage({ type: 'configure', version: this.configVersion, ...this.config });
  }

  onMessage(slot, m) {
    switch (m.type) {
      case 'ready':
        slot.ready = true;
        if (slot.retiring) this.retire(slot);
        else this.sendConfig(slot);
        break;
      case 'configured':
        slot.configuring = false;
        slot.configured = m.version;
        if (slot.retiring) this.retire(slot);
        else this.sendConfig(slot); // the config may have changed meanwhile
        break;
      case 'result': {
        const chunk = slot.chunks.shift();
        if (!chunk || chunk.start !== m.start) {
          this.fail(slot, `pool worker ${slot.id} answered for genome ${m.start}, not for the chunk it was given`);
          return;
        }
        const job = this.job;
        if (job && chunk && chunk.jobId === job.id) {
          job.out.set(m.objectives, chunk.start * OBJECTIVES);
          job.done += chunk.count;
          job.workerMs.set(slot.id, (job.workerMs.get(slot.id) || 0) + (m.ms || 0));
          if (job.done === job.n) {
            this.job = null;
            const per = [...job.workerMs.values()];
            this.lastJob = { workerMs: per.reduce((a, b) => a + b, 0), slowestMs: Math.max(0, ...per) };
            job.resolve(job.out);
          }
        }
        if (slot.retiring && !busy(slot)) this.retire(slot);
        break;
      }
      case 'error':
        this.fail(slot, `pool worker ${slot.id}: ${m.message}`);
        return;
      default:
        break;
    }
    this.pump();
    if (this.inFlight === 0) this.notifyIdle();
  }

  // Objectives of n genomes (this.genes bytes each in `genes`), OBJECTIVES per genome in the
  // same order. While paused no new chunk is handed out; the promise then waits.
  evaluate(genes, n) {
    if (this.job) return Promise.reject(new Error('Pool: a generation is already being evaluated'));
    return new Promise((resolve, reject) => {
      this.job = {
        id: ++this.jobId,
        genes,
        n,
        next: 0,
        done: 0,
        out: new Float64Array(n * OBJECTIVES),
        workerMs: new Map(), // slot id -> ms spent evaluating this generation
        resolve,
        reject,
      };
      if (n === 0) {
        this.job = null;
        resolve(new Float64Array(0));
        return;
      }
      this.pump();
    });
  }

  // Hand out chunks: every free worker its first before any gets a second. A chunk is
  // a share of what is left (half of it spread over the workers, at most 256 genomes:
  // small enough to pause quickly), and at least MIN_CHUNK.
  pump() {
    const job = this.job;
    if (!job || this.paused) return;
    const workers = Math.max(1, this.size);
    for (let depth = 1; depth <= DEPTH; depth++) {
      for (const s of this.slots) {
        if (job.next >= job.n) return;
        if (!s.ready || s.configuring || s.retiring || s.configured !== this.configVersion || s.chunks.length >= depth) continue;
        const start = job.next;
        const left = job.n - start;
        const count = Math.min(left, Math.max(MIN_CHUNK, Math.min(256, Math.ceil(left / (2 * workers)))));
        job.next += count;
        // A copy of the slice, transferred: the worker owns it, nothing is shared.
        const slice = job.genes.slice(start * this.genes, (start + count) * this.genes);
        s.chunks.push({ jobId: job.id, start, count });
        s.worker.postMessage({ type: 'eval', start, genes: slice }, [slice.buffer]);
      }
    }
  }

  pause() {
    this.paused = true;
  }

  resume() {
    this.paused = false;
    this.pump();
  }

  // Resolves once no chunk is being evaluated (after pause(), evaluation has stopped).
  idle() {
    if (this.inFlight === 0) return Promise.resolve();
    return new Promise((resolve) => this.idleWaiters.push(resolve));
  }

  notifyIdle() {
    if (this.inFlight !== 0) return;
    const w = this.idleWaiters;
    this.idleWaiters = [];
    for (const r of w) r();
  }

  // Drop the current generation (its promise resolves with null); chunks in flight are
  // ignored when they come back.
  cancel() {
    const job = this.job;
    this.job = null;
    if (job) job.resolve(null);
  }

  terminate() {
    this.cancel();
    for (const s of this.slots) s.worker.terminate();
    this.slots = [];
    this.notifyIdle();
  }
}

/** A worker that is configuring or holds chunks. */
function busy(slot) {
  return slot.configuring || slot.chunks.length > 0;
}
