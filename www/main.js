// The page's entry: loads the core once (www/lib/core.js), says so on the page if it
// cannot, and starts the playground, the page's one field (www/play/play.js, with the
// chapters of www/learn/). The evolve and train panels start from www/evolve/evolve.js.
//
// Contract with the e2e tests (xtask/src/e2e/tests.rs), kept in sync on both sides:
//   document.body.dataset.ready         'true' once the wasm is loaded and the field drawn
//   document.body.dataset.firstFrameMs  when that first frame was drawn (since navigation)
//   #error   the page's error box (www/errors.js)
// Everything about the game on screen is on #play-panel's dataset (www/play/play.js).

import { errorText, reportError } from './lib/dom.js';
import { loadCore, fillScenarioSelects } from './lib/core.js';
import { prefetch } from './play/load.js';
import { startPlayground } from './play/play.js';

async function main() {
  // A first visit opens chapter 1 (steering at equal speeds, G1): fetch its rule base
  // while the wasm loads. A link's view is known only once the core has parsed it.
  if (!location.hash || location.hash === '#') prefetch('equal', 1, 0, false);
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
    return;
  }
  try {
    fillScenarioSelects(info);
    startPlayground(info);
  } catch (e) {
    reportError(`The playground failed to start: ${errorText(e)}`);
  }
}

main();
