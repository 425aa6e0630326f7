// The train worker: FACL of both LLPs (WebTrainer, src/web/train.rs) one batch of epochs
// at a time, with moving outcome rates, the capture test of paper Fig. 4 every `every`
// epochs and the actor surface for the heat map. The page (train.js) only draws.
//
// Messages in:  {type: 'start', speeds, epochs, seed, wi, wd, every}
//               {type: 'stop'}
//               {type: 'surface', agent, x, y, fixed: [4], n}
// Messages out: {type: 'ready'}
//               {type: 'progress', epoch, epochs, rates: [[epoch, capture, invasion, timeout]],
//                tests: [captureTest], epochsPerS}          (new points since the last one)
//               {type: 'done', json, stopped}               (a feint-llp file)
//               {type: 'surface', values: Float64Array, n, agent, x, y}
//               {type: 'error', message, user}

import init, { WebTrainer } from '../pkg/feint_lab.js';
import { errorText as message } from '../lib/dom.js';
const post = (m, t) => self.postMessage(m, t || []);

// Outcome codes of WebTrainer::run (src/web/train.rs: outcome_code): 0 capture,
// 1 invasion, 2 timeout; `counts` and the rates below are in that order.

let trainer = null;
let session = 0;

const loaded = init().then(
  () => {
    post({ type: 'ready' });
    return true;
  },
  (e) => {
    post({ type: 'error', message: `The train worker could not load the WebAssembly core: ${message(e)}` });
    return false;
  }
);

const tick = () => new Promise((r) => setTimeout(r, 0));

async function train(m) {
  const id = ++session;
  if (trainer) trainer.free();
  trainer = null;
  try {
    trainer = new WebTrainer(m.speeds, m.epochs, String(m.seed), m.wi, m.wd);
  } catch (e) {
    post({ type: 'error', message: `Cannot train: ${message(e)}`, user: true });
    return;
  }
  const t = trainer;
  const epochs = t.epochs;
  // Moving rates over the last `window` epochs, one point every `stride` epochs.
  const window = Math.max(20, Math.min(500, Math.round(epochs / 20)));
  const stride = Math.max(1, Math.round(epochs / 400));
  const every = Math.max(1, Math.min(epochs, Math.floor(m.every) || Math.ceil(epochs / 20)));
  const ring = new Uint8Array(window);
  const counts = [0, 0, 0];
  let filled = 0;
  let batch = 20;
  let rates = [];
  let tests = [];
  let lastPost = 0;
  const t0 = performance.now();
  while (id === session && !t.isDone) {
    // Run up to the next capture test, in batches of about 25 ms so that stop and
    // surface requests are answered quickly.
    const toTest = every - (t.epoch % every);
    const tb = performance.now();
    const before = t.epoch;
    const out = t.run(Math.min(batch, toTest));
    const ms = performance.now() - tb;
    batch = Math.max(1, Math.min(5000, Math.round(out.length * (25 / Math.max(ms, 0.5)))));
    for (let k = 0; k < out.length; k++) {
      const slot = (before + k) % window;
      if (filled >= window) counts[ring[slot]]--;
      else filled++;
      ring[slot] = out[k];
      counts[out[k]]++;
      const e = before + k + 1;
      if (e % stride === 0 || e === epochs) rates.push([e, counts[0] / filled, counts[1] / filled, counts[2] / filled]);
    }
    if (t.epoch % every === 0 || t.isDone) tests.push(t.captureTest());
    const now = performance.now();
    if (now - lastPost > 100 || t.isDone) {
      lastPost = now;
      post({ type: 'progress', epoch: t.epoch, epochs, rates, tests, epochsPerS: t.epoch / ((now - t0) / 1000), window });
      rates = [];
      tests = [];
    }
    await tick();
  }
  if (id !== session) return;
  post({ type: 'done', json: t.toJson(), stopped: !t.isDone });
}

function surface(m) {
  if (!trainer) {
    post({ type: 'surface', values: null, n: m.n, agent: m.agent, x: m.x, y: m.y });
    return;
  }
  const values = new Float64Array(trainer.surface(m.agent, m.x, m.y, Float64Array.from(m.fixed), m.n, m.n));
  post({ type: 'surface', values, n: m.n, agent: m.agent, x: m.x, y: m.y }, [values.buffer]);
}

self.onmessage = async (e) => {
  if (!(await loaded)) return;
  const m = e.data;
  try {
    switch (m.type) {
      case 'start':
        await train(m);
        break;
      case 'stop':
        if (trainer && !trainer.isDone) {
          session++;
          post({ type: 'done', json: trainer.toJson(), stopped: true });
        }
        break;
      case 'surface':
        surface(m);
        break;
      default:
        throw new Error(`unknown message ${JSON.stringify(m.type)}`);
    }
  } catch (err) {
    post({ type: 'error', message: `The train worker failed: ${message(err)}` });
  }
};

