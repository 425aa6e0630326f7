// How the watched case's invaders fare on starts they never saw (#pl-heldout), and the
// shipped robust fronts (evolved over many starts with the robust objectives; docs/MODEL.md,
// "Evolving over many starts"). Both come from the workers' module in one worker
// (www/play/heldout-worker.js): the core parses the front and plays the held-out games,
// the function `feint robustness` calls, so the rates are the command line's bit for bit:
//
//   feint robustness --speeds S --goal G --input N [--member K] [--robust] [--defender D]
//
// with its default held-out set, which the core holds (`runRules().heldOut`, the
// worker's judge uses it). Each judgement is computed once per page.

import { runRules } from '../pkg/feint.js';
import { shippedText, frontPath, robustFrontPath, ROBUST_FRONT_SPEEDS } from '../lib/assets.js';
import { errorText } from '../lib/dom.js';

const pct = (x) => `${(100 * x).toFixed(1)} %`;
const num = (x) => (100 * x).toFixed(1);

/**
 * `line` is #pl-heldout, `data` #play-panel's dataset (`heldOut`: 'pending', 'done' or
 * 'error'; `heldOutMs`: the wall time of the last judging, cached judgements included). Returns {robustFront(speeds, goal, input), show(what), hide(), judgements()}.
 */
export function createHeldOut(line, data) {
  let worker = null;
  let nextId = 0;
  const waiting = new Map(); // id -> {resolve, reject}
  const fronts = new Map(); // "speeds-goal-input" -> Promise<robust front>
  const loaded = new Set(); // the keys of robust fronts loaded and checked
  const judged = new Map(); // key -> Promise<judgement>
  let shown = 0; // the latest show(): an older one still computing says nothing
  let last = [];

  function ask(message) {
    if (!worker) {
      // From www/ down, so that it also holds from dist's bundle (xtask/src/bundle.rs).
      worker = new Worker(new URL('../play/heldout-worker.js', import.meta.url), { type: 'module' });
      worker.onmessage = ({ data: r }) => {
        const w = waiting.get(r.id);
        waiting.delete(r.id);
        if (w) (r.ok ? w.resolve(r.value) : w.reject(new Error(r.message)));
      };
      worker.onerror = (e) => {
        const why = new Error(`the held-out worker failed: ${e.message || 'it could not start'}`);
        for (const w of waiting.values()) w.reject(why);
        waiting.clear();
        worker = null;
      };
    }
    const id = ++nextId;
    return new Promise((resolve, reject) => {
      waiting.set(id, { resolve, reject });
      worker.postMessage({ id, ...message });
    });
  }

  /**
   * The shipped robust front of a case, checked by the core: {objectives: [[f1, f2, f3]…],
   * genes, best, startDist, startSeed, starts, defender, text}. Rejects with a sentence
   * naming the file when it is missing or wrong.
   */
  function robustFront(speeds, goal, input) {
    const key = `${speeds}-${goal}-${input}`;
    if (!fronts.has(key)) {
      const path = robustFrontPath(speeds, goal, input);
      const p = shippedText(path).then(async (text) => {
        try {
          return { ...(await ask({ type: 'front', text, speeds, goal, input })), text };
        } catch (e) {
          throw new Error(`www/${path}: ${errorText(e)}`);
        }
      });
      p.then(
        () => loaded.add(key),
        () => fronts.delete(key)
      );
      fronts.set(key, p);
    }
    return fronts.get(key);
  }

  /**
   * The case's robust front when it is known to be there (shipped for its speeds, or
   * loaded before), without asking for a file that may be missing; else null.
   */
  function knownRobustFront(speeds, goal, input) {
    const key = `${speeds}-${goal}-${input}`;
    return ROBUST_FRONT_SPEEDS.includes(speeds) || loaded.has(key) ? robustFront(speeds, goal, input) : null;
  }

  // One invader judged: `who` = {front: 'paper' | 'robust' | 'none', member, text (its
  // front file)}; `llp` {key, text: Promise<string>}.
  function judge(llp, goal, defender, who) {
    const key = [llp.key, goal, defender, who.front, who.path, who.member].join('|');
    if (!judged.has(key)) {
      const p = Promise.all([llp.text, who.text]).then(([llpText, frontText]) =>
        ask({ type: 'judge', llpKey: llp.key, llp: llpText, options: { goal, front: frontText, member: who.member, defender } })
      );
      p.catch(() => judged.delete(key));
      judged.set(key, p);
    }
    return judged.get(key);
  }

  // The line: a head sentence, then one item per invader judged (text only).
  function say(head, items = []) {
    line.hidden = !head;
    const p = document.createElement('p');
    p.textContent = head;
    const list = document.createElement('ul');
    list.replaceChildren(
      ...items.map((t) => {
        const li = document.createElement('li');
        li.textContent = t;
        return li;
      })
    );
    line.replaceChildren(p, ...(items.length ? [list] : []));
  }

  /**
   * Judge and say how the watched case's invaders fare: `what` = {speeds, goal, input,
   * defender, llp: {key, text}, paper: {member, table3, slug} | null, robust: a promise of
   * {member, best} or 'missing' | null (not judged), watching: 'paper' | 'robust' | 'none'}.
   */
  async function show(what) {
    const mine = ++shown;
    const { speeds, goal, input, defender, llp } = what;
    data.heldOut = 'pending';
    // The first judgement waits until the game is on screen: the worker's module is large.
    if (!worker) await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 200)));
    const robust = await what.robust;
    if (mine !== shown) return;
    const rows = [];
    if (input === 0) rows.push({ front: 'none', member: null, text: null, path: '', name: 'Non-deceptive invader' });
    if (what.paper) {
      const { member, table3, slug } = what.paper;
      const path = frontPath(speeds, goal, input, slug);
      rows.push({ front: 'paper', member, path, text: shippedText(path), name: `Paper's-start front, member #${member}${member === table3 ? ' (Table 3)' : ''}` });
    }
    if (robust && robust !== 'missing') {
      const { member, best } = robust;
      const path = robustFrontPath(speeds, goal, input);
      rows.push({ front: 'robust', member, path, text: robustFront(speeds, goal, input).then((f) => f.text), name: `Robust front, member #${member}${member === best ? ' (best in training)' : ''}` });
    }
    const { starts, dist, seed } = runRules().heldOut;
    const head = `On ${starts} unseen ${dist} starts (held-out seed ${seed}, against ${defender}):`;
    last = [];
    say(`${head} judging…`);
    let results;
    const t0 = performance.now();
    try {
      results = await Promise.all(rows.map((r) => judge(llp, goal, defender, r)));
    } catch (e) {
      if (mine !== shown) return;
      data.heldOut = 'error';
      say(`Could not judge the invaders on unseen starts: ${errorText(e)}`);
      return;
    }
    if (mine !== shown) return;
    data.heldOutMs = (performance.now() - t0).toFixed(0);
    last = results.map((j, k) => ({ front: rows[k].front, ...j }));
    const items = results.map((j, k) => {
      const watched = rows.length > 1 && rows[k].front === what.watching ? ', watched' : '';
      return `${rows[k].name}${watched}: invades from ${pct(j.invasion_rate)} (95 % interval ${num(j.ci95[0])}–${pct(j.ci95[1])}).`;
    });
    if (robust === 'missing') items.push('No robust front is shipped for this case.');
    say(head, items);
    data.heldOut = 'done';
  }

  function hide() {
    shown++;
    last = [];
    delete data.heldOut;
    say('');
  }

  return { robustFront, knownRobustFront, show, hide, judgements: () => last };
}
