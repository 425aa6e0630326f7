// The browser half of `cargo xtask bench-web` (xtask/src/bench_web.rs), each in one
// pool worker, timed there:
// - `window.feintBenchWeb(opts)` runs the `feint bench` workload and resolves to what
//   `feint bench --json` prints (game_steps_per_s, min/max, mean_steps_per_game,
//   workload);
// - `window.feintBenchEvaluate(opts)` times the evolve workers' evaluation, the lanes
//   against one game at a time (lanes_s, one_at_a_time_s, identical).

import { shippedLlp } from '../lib/assets.js';
import { loadCore } from '../lib/core.js';

// One message to a fresh worker, resolved with its answer of type `answer`.
async function inWorker(message, answer) {
  // From www/ down, so that it also holds from dist's bundle (xtask/src/bundle.rs).
  const w = new Worker(new URL('../lab/worker.js', import.meta.url), { type: 'module' });
  try {
    return await new Promise((resolve, reject) => {
      w.onerror = (e) => reject(new Error(e.message || 'the bench worker failed'));
      w.onmessage = (e) => {
        const m = e.data;
        if (m.type === 'ready') w.postMessage(message);
        else if (m.type === answer) resolve(m);
        else if (m.type === 'error') reject(new Error(m.message));
      };
    });
  } finally {
    w.terminate();
  }
}

window.feintBenchWeb = async function feintBenchWeb(opts = {}) {
  const steps = opts.steps ?? 2_000_000;
  const repeats = opts.repeats ?? 7;
  let llp = null;
  try {
    llp = await shippedLlp('equal');
  } catch {
    llp = null; // without the shipped LLPs, `feint bench` uses pseudo-random ones too
  }
  return inWorker({ type: 'bench', llp, steps, repeats }, 'bench');
};

window.feintBenchEvaluate = async function feintBenchEvaluate(opts = {}) {
  const llp = await shippedLlp('equal');
  const genes = (await loadCore()).genes;
  return inWorker({ type: 'bench-evaluate', llp, genes, genomes: opts.genomes ?? 1000, repeats: opts.repeats ?? 5 }, 'bench-evaluate');
};
