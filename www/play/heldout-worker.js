// The watch panel's worker (www/play/heldout.js): the workers' module (www/pkg/feint_lab*,
// src/web/robustness.rs) off the main thread, so a thousand held-out games never stall
// the field. It checks a shipped robust front (robustFront) and judges an invader on
// unseen starts (WebJudge, the core function `feint robustness` calls), one judge per
// rule base, made the first time that rule base is asked for.
//
// Messages in:  {id, type: 'front', text, speeds, goal, input}
//               {id, type: 'judge', llpKey, llp, options: {goal, front, member, defender}}
//               (`llpKey` names the rule base `llp`, a feint-llp text; `options` is what
//               WebJudge.judge takes, the held-out starts the core's defaults)
// Messages out: {id, ok: true, value} or {id, ok: false, message}

import init, { robustFront, WebJudge } from '../pkg/feint_lab.js';
import { errorText } from '../lib/dom.js';

const loaded = init();
const judges = new Map(); // llpKey -> WebJudge

function judgeOf(m) {
  if (!judges.has(m.llpKey)) judges.set(m.llpKey, new WebJudge(m.llp));
  return judges.get(m.llpKey);
}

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
        : judgeOf(m).judge(m.options);
    self.postMessage({ id: m.id, ok: true, value });
  } catch (e) {
    self.postMessage({ id: m.id, ok: false, message: errorText(e) });
  }
};
