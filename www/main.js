// The page's entry: loads the core once (www/lib/core.js), says so on the page if it
// cannot, and starts the playground, the page's one field (www/play/play.js, with the
// chapters of www/learn/), then the evolve and train panels (www/lab/evolve.js).
//
// The first drawn field waits only for what it needs: the wasm and chapter 1's rule base.
// The playground's modules (index.html preloads them) are imported here rather than
// statically, so the wasm compiles and the field is drawn while they arrive. The lab
// panels below the field (Evolve, Train: their modules, workers and charts), which nobody
// sees at first, load when they are scrolled near or first used (focused, or a chapter
// asking them to evolve); index.html and style.css reserve their space, so nothing jumps.
//
// Contract with the e2e tests (xtask/src/e2e/tests.rs), kept in sync on both sides:
//   document.body.dataset.ready         'true' once the wasm is loaded and the field drawn
//   document.body.dataset.lab           'loading', then 'ready' once the lab panels started
//   document.body.dataset.firstFrameMs  when that first frame was drawn (since navigation)
//   #error   the page's error box (www/errors.js)
//   performance marks feint:* of the start-up's steps (www/lib/marks.js; cargo xtask bench-web)
// Everything about the game on screen is on #play-panel's dataset (www/play/play.js).

import { errorText, reportError } from './lib/dom.js';
import { loadCore, fillScenarioSelects, shippedRuleBase } from './lib/core.js';
import { mark, whenMarked } from './lib/marks.js';
import { PlayGame } from './pkg/feint.js';
import { createRenderer } from './draw.js';

// Chapter 1's game (www/learn/race.js): steering at equal speeds to G1 from the paper's
// start, against the paper's defender.
const FIRST_VISIT = { speeds: 'equal', goal: 1 };

/**
 * A first visit: chapter 1's game as it waits for the visitor at its start, drawn as soon
 * as the core has parsed its rule base, while the playground's modules still arrive. The
 * playground draws the same frame when it starts and takes the field over; if it has
 * drawn already, nothing is drawn here.
 */
function drawWaitingField(info, rb) {
  if (document.getElementById('play-panel').dataset.ready === 'true') return;
  const game = new PlayGame(rb, FIRST_VISIT.goal);
  try {
    const renderer = createRenderer(document.getElementById('pl-field'));
    renderer.resize();
    const trails = { invader: [], defender: [], count: 1 };
    renderer.draw({ info, goals: info.goals, trueGoal: FIRST_VISIT.goal, row: game.row(), trails, time: 0, pretend: true });
    mark('field-drawn');
  } finally {
    game.free();
  }
}

/** How far below the screen the lab panels start to load: a quarter of a screen. */
const LAB_MARGIN = '0px 0px 25% 0px';

/**
 * `wanted` resolves once the lab panels are scrolled near or first used; a `feint:evolve`
 * asked of them before they started (chapter 5's Evolve button) is asked again by
 * `replay()` once they have.
 */
function whenLabWanted() {
  const panels = ['evolve-panel', 'train-panel'].map((id) => document.getElementById(id)).filter(Boolean);
  const asked = [];
  let onAsk = null;
  const wanted = new Promise((resolve) => {
    const io = new IntersectionObserver(
      (entries) => {
        if (!entries.some((e) => e.isIntersecting)) return;
        io.disconnect();
        resolve();
      },
      { rootMargin: LAB_MARGIN }
    );
    for (const p of panels) {
      io.observe(p);
      p.addEventListener('focusin', () => resolve(), { once: true });
    }
    onAsk = (e) => {
      asked.push(e.detail);
      resolve();
    };
    window.addEventListener('feint:evolve', onAsk);
  });
  const replay = () => {
    window.removeEventListener('feint:evolve', onAsk);
    for (const detail of asked.splice(0)) window.dispatchEvent(new CustomEvent('feint:evolve', { detail }));
  };
  return { wanted, replay };
}

async function main() {
  mark('main');
  const lab = whenLabWanted();
  // Inside another page's <feint-playground> or mount(): answer it (www/play/embed-host.js).
  const link = location.hash;
  const embedded = window.parent !== window ? import('./play/embed-host.js').then((m) => m.listen(link)) : null;
  const playground = import('./play/play.js');
  // A first visit opens chapter 1: its rule base is fetched and parsed as soon as the core
  // is there. A link's view is known only once the playground has read it. A failure is
  // not kept: the playground tries again and says why.
  const firstRuleBase = !location.hash || location.hash === '#' ? shippedRuleBase(FIRST_VISIT.speeds) : null;
  if (firstRuleBase) firstRuleBase.catch(() => {});
  let info;
  try {
    info = await loadCore();
  } catch (e) {
    reportError(
      `Could not load the WebAssembly core (www/pkg/feint_bg.wasm): ${errorText(e)}. ` +
        'If you serve the page yourself, build it first with `cargo xtask serve` or `cargo xtask dist`.'
    );
    const box = document.getElementById('pl-outcome');
    if (box) box.textContent = 'Not running: see the message above.';
    if (embedded) embedded.then((h) => h.fail(`The playground could not load its WebAssembly core: ${errorText(e)}.`));
    return;
  }
  fillScenarioSelects(info);
  if (firstRuleBase) {
    firstRuleBase.then(
      (rb) => {
        try {
          drawWaitingField(info, rb);
        } catch (e) {
          reportError(`The field could not be drawn: ${errorText(e)}`);
        }
      },
      () => undefined
    );
  }
  try {
    const { startPlayground } = await playground;
    const controls = startPlayground(info);
    if (embedded) embedded.then((h) => h.attach(info, controls));
  } catch (e) {
    reportError(`The playground failed to start: ${errorText(e)}`);
    if (embedded) embedded.then((h) => h.fail(`The playground failed to start: ${errorText(e)}.`));
  }
  whenMarked('first-frame').then(() => {
    document.body.dataset.ready = 'true';
  });
  // The lab panels start once wanted, and never before the field is drawn (or, if it
  // never is, soon after).
  await lab.wanted;
  await Promise.race([whenMarked('first-frame'), new Promise((r) => setTimeout(r, 3000))]);
  document.body.dataset.lab = 'loading';
  try {
    const { startPanels } = await import('./lab/evolve.js');
    startPanels(info);
    document.body.dataset.lab = 'ready';
  } catch (e) {
    reportError(`The evolve and train panels failed to load: ${errorText(e)}`);
  }
  lab.replay();
}

main();
