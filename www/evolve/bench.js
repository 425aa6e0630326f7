// The browser half of `cargo xtask bench-web` (xtask/src/bench_web.rs): the `feint bench`
// workload in one pool worker, timed there. `window.feintBenchWeb(opts)` resolves to
// what `feint bench --json` prints (game_steps_per_s, min/max, mean_steps_per_game,
// workload).

import { shippedLlp } from '../lib/assets.js';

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
