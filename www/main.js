// The playground's wiring: load the wasm core, own the running game, connect the controls,
// drive the animation. Drawing lives in draw.js; error capture in errors.js.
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

import { WebGame } from './pkg/feint.js';
import { createRenderer, FRAME } from './draw.js';
import { $, errorText, reportError } from './lib/dom.js';
import { shippedLlp } from './lib/assets.js';
import { loadCore, fillScenarioSelects } from './lib/core.js';

// Game seconds per second of wall-clock time at each playback tier.
const STEPS_PER_SECOND = 10; // 1 / dt: real time

// Show a failure on the page (errors.js); if nothing can run, say so in the status line.
function report(message, { stopped = true } = {}) {
  reportError(message);
  const outcome = document.getElementById('outcome');
  if (outcome && stopped) outcome.textContent = 'Not running: see the message above.';
}

class Trail {
  constructor(capacity) {
    this.invader = new Float64Array(2 * capacity);
    this.defender = new Float64Array(2 * capacity);
    this.count = 0;
  }
  push(f, k) {
    if (this.count * 2 >= this.invader.length) return;
    const i = 2 * this.count;
    this.invader[i] = f[k + FRAME.XI];
    this.invader[i + 1] = f[k + FRAME.YI];
    this.defender[i] = f[k + FRAME.XD];
    this.defender[i + 1] = f[k + FRAME.YD];
    this.count++;
  }
}

function policyNote(p) {
  if (p.trained) {
    return (
      `Trained policies in use: both cars are driven by ${p.source}; the defender steers by its belief ` +
      `(${p.belief}). This game is not deceptive: the invader heads straight for its true goal.`
    );
  }
  return (
    `Baseline policies in use. Invader: ${p.invader}. Defender: ${p.defender}. ` +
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
  const goals = info.goals;
  let game = null;
  let trail = null;
  let frame = null;
  let carry = 0;
  let last = 0;
  let dirty = true;
  let frames = 0;
  let drawMs = 0;
  let games = 0;

  // Games start asynchronously (the policy file may still be on its way); a newer
  // request supersedes an older one still waiting.
  let request = 0;
  async function newGame() {
    const mine = ++request;
    const speeds = controls.speeds.value;
    const goal = Number(controls.goal.value);
    let text = null;
    let failure = null;
    try {
      // The shipped rule base of the scenario (www/policies/, checked by loadRuleBase).
      text = await shippedLlp(speeds);
    } catch (e) {
      failure = errorText(e);
    }
    if (mine !== request) return;
    const next = new WebGame(speeds, goal);
    if (text !== null) {
      try {
        next.loadRuleBase(text);
      } catch (e) {
        failure = errorText(e);
      }
    }
    if (failure !== null) {
      report(
        `Could not load the trained policies for ${speeds} speeds: ${failure}. ` +
          'The greedy baselines drive instead.',
        { stopped: false }
      );
    }
    if (game) game.free();
    game = next;
    trail = new Trail(info.maxSteps + 1);
    frame = game.frame();
    trail.push(frame, 0);
    carry = 0;
    games++;
    body.dataset.games = String(games);
    body.dataset.speeds = speeds;
    body.dataset.goal = String(goal);
    body.dataset.trained = String(game.policies().trained);
    delete body.dataset.outcome;
    outcomeEl.textContent = outcomeText(undefined);
    $('policy-note').textContent = policyNote(game.policies());
    dirty = true;
  }

  function restart() {
    newGame().catch((e) => report(`Could not start a game: ${errorText(e)}`));
  }

  function advance(dtSeconds) {
    if (!game || game.outcome) return;
    carry += dtSeconds * STEPS_PER_SECOND * Number(controls.playback.value);
    const n = Math.floor(carry);
    if (n <= 0) return;
    carry -= n;
    // One typed array per animation frame: FRAME.LEN values for each step taken.
    const buf = game.advance(n);
    for (let k = 0; k < buf.length; k += FRAME.LEN) trail.push(buf, k);
    if (buf.length > 0) {
      frame = buf.subarray(buf.length - FRAME.LEN);
      dirty = true;
    }
    const outcome = game.outcome;
    if (outcome) {
      body.dataset.outcome = outcome;
      outcomeEl.textContent = outcomeText(outcome, game.time, game.trueGoal);
    }
  }

  function render() {
    const t0 = performance.now();
    renderer.draw({
      info,
      goals,
      trueGoal: game.trueGoal,
      frame,
      trails: trail,
      time: game.time,
      outcome: game.outcome,
    });
    clock.textContent = `t = ${game.time.toFixed(1)} s · distance ${game.distance.toFixed(1)}`;
    frames++;
    drawMs += performance.now() - t0;
    body.dataset.frames = String(frames);
    body.dataset.time = game.time.toFixed(1);
    // Mean draw time per frame and time to the first frame since navigation, in ms.
    body.dataset.drawMs = (drawMs / frames).toFixed(2);
    if (body.dataset.ready !== 'true') {
      body.dataset.firstFrameMs = performance.now().toFixed(0);
      body.dataset.ready = 'true';
    }
  }

  function tick(now) {
    // Clamp the step after a background tab or a breakpoint: never a burst of many seconds.
    const dt = last ? Math.min((now - last) / 1000, 0.25) : 0;
    last = now;
    try {
      // Until the observer's first report (a frame late), whether the canvas has a box:
      // none when the link's hide=page hid it (main() waits until the view is applied).
      const shown = onScreen ?? canvas.getClientRects().length > 0;
      if (shown) advance(dt);
      if (dirty && game && shown) {
        dirty = false;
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
  let onScreen = null; // unknown until the observer reports
  new IntersectionObserver((entries) => {
    onScreen = entries[entries.length - 1].isIntersecting;
    body.dataset.onScreen = String(onScreen);
    if (onScreen) dirty = true;
  }).observe(canvas);

  const observer = new ResizeObserver((entries) => {
    if (renderer.resize(entries[0])) dirty = true;
  });
  try {
    observer.observe(canvas, { box: 'device-pixel-content-box' });
  } catch {
    observer.observe(canvas); // browsers without device-pixel-content-box
  }
  window.addEventListener('resize', () => {
    if (renderer.resize()) dirty = true;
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
