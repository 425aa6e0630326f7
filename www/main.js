// The playground's own field at the top of the page: a live game from the paper's test
// start, stepped in wasm by the same game component as the watch/play panel (a PlayGame
// behind a live source, www/play/source.js) and drawn by draw.js in the same row layout.
// The invader heads straight for its true goal (no deception); the defender steers by its
// belief. Without the shipped rule bases the greedy baselines drive, and the page says why.
//
// Contract with the e2e tests (xtask/src/e2e/tests.rs), kept in sync on both sides:
//   document.body.dataset.ready    'true' once the wasm is loaded and a first frame drawn
//   document.body.dataset.frames   number of frames drawn so far
//   document.body.dataset.games    number of games started
//   document.body.dataset.time     game time of the frame on screen, s
//   document.body.dataset.speeds / .goal   the running game's scenario and true goal
//   document.body.dataset.trained  'true' when the shipped trained LLPs drive, else 'false'
//   document.body.dataset.outcome  'capture' | 'invasion' | 'timeout' once the game ended
//   document.body.dataset.firstFrameMs / .drawMs   time to first frame, mean draw time
//   #outcome, #clock, #policy-note, #error   (index.html)

import { PlayGame } from './pkg/feint.js';
import { createRenderer } from './draw.js';
import { $, errorText, reportError } from './lib/dom.js';
import { loadCore, fillScenarioSelects, shippedRuleBase } from './lib/core.js';
import { liveSource } from './play/source.js';

// Show a failure on the page (errors.js); if nothing can run, say so in the status line.
function report(message, { stopped = true } = {}) {
  reportError(message);
  const outcome = document.getElementById('outcome');
  if (outcome && stopped) outcome.textContent = 'Not running: see the message above.';
}

// What drives the cars, for #policy-note: `rb` is the rule base's info(), or null while
// the greedy baselines drive.
function policyNote(rb) {
  if (rb) {
    return (
      `Trained policies in use: both cars are driven by FACL-trained LLPs (${rb.epochs} epochs, seed ${rb.seed}, W_I = ${rb.wi}, W_D = ${rb.wd}); ` +
      "the defender steers by its belief (eq. 13: the goal the invader's distance shrank most toward). " +
      'This game is not deceptive: the invader heads straight for its true goal.'
    );
  }
  return (
    'Baseline policies in use. Invader: greedy baseline: steers straight at its goal. Defender: greedy baseline: steers straight at the invader. ' +
    'No trained rule base is loaded, so no learned or deceptive play is shown.'
  );
}

function outcomeText(outcome, time, goal) {
  switch (outcome) {
    case 'capture':
      return `Capture: the defender caught the invader at t = ${time.toFixed(1)} s.`;
    case 'invasion':
      return `Invasion: the invader reached its true goal G${goal} at t = ${time.toFixed(1)} s.`;
    case 'timeout':
      return `Timeout: nobody won within ${time.toFixed(0)} s.`;
    default:
      return 'Playing…';
  }
}

function start(info) {
  const canvas = $('field');
  const renderer = createRenderer(canvas);
  const body = document.body;
  const controls = { speeds: $('speeds'), goal: $('goal'), playback: $('playback'), restart: $('restart') };
  const clock = $('clock');
  const outcomeEl = $('outcome');
  const stepsPerSecond = 1 / info.dt; // real time at playback 1
  const view = { source: null, goal: 1, carry: 0, last: 0, dirty: true, onScreen: null };
  const perf = { frames: 0, drawMs: 0, games: 0 };

  // Games start asynchronously (the policy file may still be on its way); a newer
  // request supersedes an older one still waiting.
  let request = 0;
  async function newGame() {
    const mine = ++request;
    const speeds = controls.speeds.value;
    const goal = Number(controls.goal.value);
    let rb = null;
    let failure = null;
    try {
      rb = await shippedRuleBase(speeds);
    } catch (e) {
      failure = errorText(e);
    }
    if (mine !== request) return;
    if (failure !== null) {
      report(`Could not load the trained policies for ${speeds} speeds: ${failure}. The greedy baselines drive instead.`, { stopped: false });
    }
    // The non-deceptive invader: every step heads for the true goal.
    const game = rb ? new PlayGame(rb, goal) : PlayGame.baseline(speeds, goal);
    if (view.source) view.source.free();
    view.source = liveSource(info, game, (g) => g.stepGoal(goal));
    view.goal = goal;
    view.carry = 0;
    perf.games++;
    Object.assign(body.dataset, { games: String(perf.games), speeds, goal: String(goal), trained: String(!!rb) });
    delete body.dataset.outcome;
    outcomeEl.textContent = outcomeText(undefined);
    $('policy-note').textContent = policyNote(rb ? rb.info() : null);
    view.dirty = true;
  }

  function restart() {
    newGame().catch((e) => report(`Could not start a game: ${errorText(e)}`));
  }

  function advance(dtSeconds) {
    const src = view.source;
    if (!src || src.outcome) return;
    view.carry += dtSeconds * stepsPerSecond * Number(controls.playback.value);
    const n = Math.floor(view.carry);
    if (n <= 0) return;
    view.carry -= n;
    src.reach(src.count - 1 + n);
    view.dirty = true;
    if (src.outcome) {
      const k = src.count - 1;
      body.dataset.outcome = src.outcome;
      outcomeEl.textContent = outcomeText(src.outcome, src.at(k, 't'), view.goal);
    }
  }

  function render() {
    const t0 = performance.now();
    const src = view.source;
    const k = src.count - 1;
    const time = src.at(k, 't');
    src.trail.count = src.count;
    renderer.draw({ info, goals: info.goals, trueGoal: view.goal, row: src.row(k), trails: src.trail, time, outcome: src.outcome });
    clock.textContent = `t = ${time.toFixed(1)} s · distance ${src.game.distance.toFixed(1)}`;
    perf.frames++;
    perf.drawMs += performance.now() - t0;
    body.dataset.frames = String(perf.frames);
    body.dataset.time = time.toFixed(1);
    // Mean draw time per frame and time to the first frame since navigation, in ms.
    body.dataset.drawMs = (perf.drawMs / perf.frames).toFixed(2);
    if (body.dataset.ready !== 'true') {
      body.dataset.firstFrameMs = performance.now().toFixed(0);
      body.dataset.ready = 'true';
    }
  }

  function tick(now) {
    // Clamp the step after a background tab or a breakpoint: never a burst of many seconds.
    const dt = view.last ? Math.min((now - view.last) / 1000, 0.25) : 0;
    view.last = now;
    try {
      // Until the observer's first report (a frame late), whether the canvas has a box:
      // none when the link's hide=page hid it (main() waits until the view is applied).
      const shown = view.onScreen ?? canvas.getClientRects().length > 0;
      if (shown) advance(dt);
      if (view.dirty && view.source && shown) {
        view.dirty = false;
        render();
      }
    } catch (e) {
      report(`The playground stopped: ${errorText(e)}`);
      return;
    }
    requestAnimationFrame(tick);
  }

  // A canvas that is off-screen (scrolled away, or hidden by an embed's hide=page) pauses:
  // no game steps, no drawing, until it is back.
  new IntersectionObserver((entries) => {
    view.onScreen = entries[entries.length - 1].isIntersecting;
    body.dataset.onScreen = String(view.onScreen);
    if (view.onScreen) view.dirty = true;
  }).observe(canvas);

  const observer = new ResizeObserver((entries) => {
    if (renderer.resize(entries[0])) view.dirty = true;
  });
  try {
    observer.observe(canvas, { box: 'device-pixel-content-box' });
  } catch {
    observer.observe(canvas); // browsers without device-pixel-content-box
  }
  window.addEventListener('resize', () => {
    if (renderer.resize()) view.dirty = true;
  });

  controls.restart.addEventListener('click', restart);
  controls.speeds.addEventListener('change', restart);
  controls.goal.addEventListener('change', restart);

  renderer.resize();
  restart();
  requestAnimationFrame(tick);
}

async function main() {
  let info;
  try {
    info = await loadCore();
  } catch (e) {
    report(
      `Could not load the WebAssembly core (www/pkg/feint_bg.wasm): ${errorText(e)}. ` +
        'If you serve the page yourself, build it first with `cargo xtask serve` or `cargo xtask dist`.'
    );
    return;
  }
  // The watch/play panel applies the link's view (an embed's hide=page hides this field);
  // wait for it, so that a hidden field never starts. The same module instance as the
  // page's <script>; if it cannot load, this field starts anyway.
  await import('./play/play.js').then(
    (m) => m.viewApplied,
    () => undefined
  );
  try {
    fillScenarioSelects(info);
    start(info);
  } catch (e) {
    report(`The playground failed to start: ${errorText(e)}`);
  }
}

main();
