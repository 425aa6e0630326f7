// The watch panel's worker (www/play/heldout.js): the workers' module (www/pkg/feint_lab*,
// src/web/robustness.rs) off the main thread, so a thousand held-out games never stall
// the field. It checks a shipped robust front (robustFront) and judges an invader on
// unseen starts (judgeHeldOut, the core function `feint robustness` calls).
//
// Messages in:  {id, type: 'front', text, speeds, goal, input}
//               {id, type: 'judge', llp, goal, front, member, defender, starts, dist, seed}
// Messages out: {id, ok: true, value} or {id, ok: false, message}

import init, { robustFront, judgeHeldOut } from '../pkg/feint_lab.js';
import { errorText } from '../lib/dom.js';

const loaded = init();

self.onmessage = async ({ data: m }) => {
  try {
    await loaded;
  } catch (e) {
    self.postMessage({ id: m.id, ok: false, message: `could not load the WebAssembly core (www/pkg/feint_lab_bg.wasm): ${errorText(e)}` });
    return;
  }
  try {
    const value =
      m.type === 'front'
        ? robustFront(m.text, m.speeds, m.goal, m.input)
        : judgeHeldOut(m.llp, m.goal, m.front ?? undefined, m.member ?? undefined, m.defender, m.starts, m.dist, m.seed);
    self.postMessage({ id: m.id, ok: true, value });
  } catch (e) {
    self.postMessage({ id: m.id, ok: false, message: errorText(e) });
  }
};
