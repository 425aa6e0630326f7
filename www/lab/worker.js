// A pool worker (pool.js): its own instance of the wasm core, evaluating slices of a
// generation with WebEvaluator (src/web/evolve.rs), and running the `feint bench`
// workload for `cargo xtask bench-web` (WebBench).
//
// Messages in:  {type: 'configure', version, llp, goal, input}
//               {type: 'eval', start, genes: Uint8Array}            (GENES bytes per genome)
//               {type: 'bench', llp, steps, repeats}
//               {type: 'bench-evaluate', llp, genomes, repeats}
// Messages out: {type: 'ready'} once the wasm is loaded, before any work;
//               {type: 'configured', version}; {type: 'result', start, objectives: Float64Array, ms};
//               {type: 'bench', ...}; {type: 'bench-evaluate', ...}; {type: 'error', message}.

import init, { WebEvaluator, WebBench } from '../pkg/feint_lab.js';
import { errorText as message } from '../lib/dom.js';

let evaluator = null;

const loaded = init().then(
  () => {
    self.postMessage({ type: 'ready' });
    return true;
  },
  (e) => {
    self.postMessage({ type: 'error', message: `could not load the WebAssembly core (www/pkg/feint_lab_bg.wasm): ${message(e)}` });
    return false;
  }
);

// The `feint bench` measurement (src/bin/feint/bench.rs): a warm-up of a quarter of the
// steps, then the median of `repeats` timed runs.
function bench(m) {
  const w = new WebBench(m.llp ?? undefined);
  try {
    w.run(m.steps / 4);
    const rates = [];
    let stepsPerGame = 0;
    let checksum = 0;
    for (let k = 0; k < Math.max(1, m.repeats); k++) {
      const t = performance.now();
      const r = w.run(m.steps);
      const dt = (performance.now() - t) / 1000;
      rates.push(r.steps / dt);
      stepsPerGame = r.steps / r.games;
      checksum += r.checksum;
    }
    rates.sort((a, b) => a - b);
    return {
      type: 'bench',
      workload: w.describe(),
      game_steps_per_s: rates[Math.floor(rates.length / 2)],
      min_steps_per_s: rates[0],
      max_steps_per_s: rates[rates.length - 1],
      mean_steps_per_game: stepsPerGame,
      repeats: rates.length,
      steps_per_repeat: m.steps,
      checksum,
    };
  } finally {
    w.free();
  }
}

// The page's evaluation both ways for `cargo xtask bench-web`: `genomes` seeded random
// genomes of the equal-speed G1 case, input set 1, evaluated by the lanes (`evaluate`)
// and one game at a time (`evaluateOneAtATime`), alternating, `repeats` times each; the
// medians, and whether the two gave the same objectives bit for bit.
function benchEvaluate(m) {
  const ev = new WebEvaluator(m.llp, 1, 1);
  try {
    const genes = new Uint8Array(m.genomes * m.genes);
    let x = 0x2545f491;
    for (let i = 0; i < genes.length; i++) {
      x = (Math.imul(x, 1103515245) + 12345) >>> 0;
      genes[i] = 1 + ((x >>> 16) % 3);
    }
    const time = (f) => {
      const t = performance.now();
      const out = f(genes);
      return [(performance.now() - t) / 1000, out];
    };
    const lanes = [];
    const one = [];
    let identical = true;
    for (let k = 0; k < Math.max(1, m.repeats); k++) {
      const [a, outA] = time((g) => ev.evaluate(g));
      const [b, outB] = time((g) => ev.evaluateOneAtATime(g));
      lanes.push(a);
      one.push(b);
      const bitsA = new Uint32Array(outA.buffer);
      const bitsB = new Uint32Array(outB.buffer);
      identical &&= bitsA.length === bitsB.length && bitsA.every((v, i) => v === bitsB[i]);
    }
    const median = (v) => v.sort((p, q) => p - q)[Math.floor(v.length / 2)];
    return { type: 'bench-evaluate', genomes: m.genomes, repeats: lanes.length, lanes_s: median(lanes), one_at_a_time_s: median(one), identical };
  } finally {
    ev.free();
  }
}

self.onmessage = async (e) => {
  const m = e.data;
  if (!(await loaded)) return;
  try {
    switch (m.type) {
      case 'configure':
        if (evaluator) evaluator.free();
        evaluator = null;
        evaluator = new WebEvaluator(m.llp, m.goal, m.input);
        self.postMessage({ type: 'configured', version: m.version });
        break;
      case 'eval': {
        if (!evaluator) throw new Error('asked to evaluate before being configured');
        const t = performance.now();
        const objectives = evaluator.evaluate(m.genes);
        const ms = performance.now() - t;
        self.postMessage({ type: 'result', start: m.start, objectives, ms }, [objectives.buffer]);
        break;
      }
      case 'bench':
        self.postMessage(bench(m));
        break;
      case 'bench-evaluate':
        self.postMessage(benchEvaluate(m));
        break;
      default:
        throw new Error(`unknown message ${JSON.stringify(m.type)}`);
    }
  } catch (err) {
    self.postMessage({ type: 'error', message: message(err) });
  }
};
