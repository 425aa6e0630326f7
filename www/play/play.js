// The playground: the section #play-panel of index.html, the page's one field. The
// guided chapters (www/learn/) and the sandbox's watch and play modes show their games on
// it. This file only wires the parts around its one state object (www/play/state.js):
//
//   load.js      the game the controls describe, and its source (source.js): a whole game
//                computed by the core (watch) or a PlayGame the visitor steps (play)
//   timeline.js  the pretended goal and the belief over time; scrubbing
//   front.js     the visitor's finished game on the case's fronts
//   overlays.js  the optimal strategy and the fuzzy rules firing (rules.js draws them)
//   share.js     the view in the URL hash; copy link and embed code
//   input.js     keys and pointer in the play modes (a played game waits for the first)
//   drag.js      dragging a car while paused (the chapter on who can win)
//   endcard.js   the end card of a played game; best.js the case's best in localStorage
//   ../learn/    the chapters: which view each shows and its "try it"
//   defender.js  the defender's belief model, and so the fronts watched
//   posterior.js the Bayesian defender's posterior: bars beside the field, timeline band
//
// Contract with the e2e tests (xtask/src/e2e/play_tests.rs), on #play-panel's dataset:
//   ready 'true' once a first frame is drawn; mode; speeds; goal; input; member
//   defender (canonical, as the core writes it); evolvedAgainst (the watched front's
//   defender, watching an evolved invader); posterior (at the row on screen, 4 decimals)
//   step / steps (current row, rows in the watched game); games (games started)
//   outcome 'capture' | 'invasion' | 'timeout' once the frame on screen is the end
//   firstFrameMs (since navigation), frameMs (mean rAF interval while playing), drawMs
//   computeMs: the main-thread time of computing the watched game (watchGame)
//   rules: firing-rule counts per controller ('16,16,16') while #pl-rules is checked
//   llp: 'shipped' | 'custom' (a rule base from Train, trained or imported, drives the cars)
//   trained: 'true' when trained LLPs drive, 'false' when the greedy baselines do
//   waiting: 'true' while a played game waits for the visitor's first input
//   endCard: the outcome while the end card shows; learn: the chapter (0: the sandbox)
//   learnTry: 'success' | 'failure' once the chapter's "try it" judged what was done
//   document.body.dataset.ready / .firstFrameMs: the same first frame, for the page
//   window.__feintTrajectory() -> the watched game's rows, flat numbers (9 per row)
//   window.__feintRules() -> the rules overlay's data at the instant drawn (RuleView.at)
//   window.__feintPosterior() -> the game's posteriors so far, flat (3 per row; [] if none)
// Events: listens for 'feint:watch' {speeds, goal, input, genes, label} (www/evolve/) and
// 'feint:llp' {speeds, json, label} (the trained LLP replaces the shipped one).

import { createRenderer } from '../draw.js';
import { $, errorText, showError as say } from '../lib/dom.js';
import { createState, current, atEnd } from './state.js';
import { createLoader } from './load.js';
import { createTimeline } from './timeline.js';
import { createFrontFigure } from './front.js';
import { createOverlays } from './overlays.js';
import { createShare } from './share.js';
import { createInput } from './input.js';
import { createDrag } from './drag.js';
import { createEndCard } from './endcard.js';
import { createBest } from './best.js';
import { createLearn } from '../learn/learn.js';
import { createDefender } from './defender.js';
import { createPosteriorBars } from './posterior.js';

const HELP = {
  watch:
    'Watch: the invader (vermillion) pretends to head for the goal at the end of its dashed line; the defender (blue) defends the goal ringed in purple, the one it believes in (for the paper’s defender, the goal the invader has most recently approached fastest). Drag the timeline to scrub.',
  steer: 'Steer the invader: ← → or A / D, or hold the pointer (or a finger) on the field to steer toward it. Reach your true goal without being caught. The game starts on your first input; Space pauses.',
  hlp: 'Be the higher-level policy: press 1, 2 or 3 (or tap a goal) to choose the goal you pretend to head for; the learned controller drives there. The game starts on your first input; Space pauses.',
};

// The line for screen readers (#pl-live) changes at most this often while a game runs.
const LIVE_MS = 3000;
const reducedMotion = () => !!(window.matchMedia && window.matchMedia('(prefers-reduced-motion: reduce)').matches);


export function startPlayground(info) {
  const ids = ['field', 'timeline', 'outcome', 'live', 'prompt', 'mode', 'speeds', 'goal', 'defender', 'input', 'member', 'play', 'step', 'tier', 'replay', 'info', 'help', 'error', 'notice'];
  const el = Object.fromEntries(ids.map((id) => [id, $(`pl-${id}`)]));
  Object.assign(el, {
    panel: $('play-panel'),
    frontFig: $('pl-front-fig'),
    front: $('pl-front'),
    copyLink: $('pl-copy-link'),
    copyEmbed: $('pl-copy-embed'),
    shareText: $('pl-share-text'),
    policyNote: $('policy-note'),
  });
  const data = el.panel.dataset;
  const state = createState(info);
  const renderer = createRenderer(el.field);
  const stepsPerSecond = 1 / info.dt;
  const perf = { frames: 0, drawMs: 0, rafN: 0, rafSum: 0, lastNow: 0 };

  const showError = (text) => say(el.error, text);
  // A link with thousands of bad keys gets the first few notices and a count, not a
  // paragraph each.
  const MAX_NOTICES = 5;
  const notify = (lines) => {
    if (!lines.length) return;
    const shown = lines.slice(0, MAX_NOTICES);
    if (lines.length > MAX_NOTICES) shown.push(`… and ${lines.length - MAX_NOTICES} more problems with the link.`);
    say(el.notice, shown);
  };
  const redraw = () => {
    share.write();
    if (data.ready === 'true') render();
  };
  const best = createBest(notify);

  const defender = createDefender(el.defender, info);
  const posterior = createPosteriorBars($('pl-posterior'), data);
  const share = createShare(el, state, { notify, showError, defender });
  const overlays = createOverlays(el, state, { showError, changed: redraw });
  const front = createFrontFigure(el.frontFig, el.front);
  const input = createInput(el, state, renderer, {
    togglePause: () => setPlaying(!state.playing),
    begin,
  });
  const drag = createDrag(el.field, renderer, info, {
    enabled: () => !!learn.dragging && !state.playing,
    pose: () => state.pose || poseOf(state.source ? state.source.row(current(state)) : null),
    moved(p) {
      state.pose = p;
      state.dirty = true;
    },
    dropped(p) {
      state.pose = p;
      state.dirty = true;
      learn.dropped(p);
    },
  });
  const R = info.ROW;
  const poseOf = (row) => (row ? { xI: row[R.xI], yI: row[R.yI], xD: row[R.xD], yD: row[R.yD] } : { xI: 0, yI: 0, xD: 0, yD: 0 });
  // The row drawn: the game's, with the cars where the visitor dragged them.
  function posed(row) {
    if (!state.pose) return row;
    const r = Float64Array.from(row);
    r[R.xI] = state.pose.xI;
    r[R.yI] = state.pose.yI;
    r[R.xD] = state.pose.xD;
    r[R.yD] = state.pose.yD;
    return r;
  }
  const timeline = createTimeline(el.timeline, state, (k) => {
    state.idx = k;
    setPlaying(false);
    state.dirty = true;
  });
  const loader = createLoader(el, state, {
    defender,
    overlays,
    front,
    input,
    showError,
    notify,
    started() {
      const src = state.source;
      // A game a person plays waits for the first input; a watched game plays, unless
      // the visitor asked for less motion or the chapter wants it still.
      state.waiting = src.live && !src.baselineWatch;
      state.ended = false;
      state.pose = null;
      state.lastLive = 0;
      endCard.hide();
      setPlaying(!state.waiting && !reducedMotion() && !learn.still);
      el.prompt.hidden = !state.waiting;
      data.waiting = String(state.waiting);
      if (state.waiting) best.check();
      showError('');
      share.write();
      state.firstFrame = true;
      state.dirty = true;
      learn.started(src);
    },
  });
  const restart = () => loader.load();
  const endCard = createEndCard(el, {
    again: () => {
      restart();
      el.field.focus();
    },
    watch: () => {
      learn.open(0);
      el.mode.value = 'watch';
      el.input.value = '1';
      if (el.goal.value === 'random') el.goal.value = String(state.trueGoal);
      state.explicitMember = null;
      el.tier.value = '4';
      updateHelp();
      restart();
    },
  });
  const learn = createLearn({
    el,
    state,
    info,
    renderer,
    restart,
    updateHelp,
    setPlaying,
    showError,
    write: () => share.write(),
    redraw: () => {
      state.dirty = true;
    },
  });

  /** The visitor's first input: a waiting game starts. */
  function begin() {
    if (!state.waiting) return;
    state.waiting = false;
    el.prompt.hidden = true;
    data.waiting = 'false';
    setPlaying(true);
    state.dirty = true;
  }
  el.prompt.addEventListener('click', () => {
    begin();
    el.field.focus();
  });
  function updateHelp() {
    el.panel.classList.toggle('pl-playing-mode', el.mode.value !== 'watch');
    el.help.textContent = HELP[el.mode.value];
  }

  function setPlaying(p) {
    state.playing = p;
    el.play.textContent = p ? 'Pause' : 'Play';
  }

  // Playing moves the row on screen at the tier's pace; a live source takes the steps
  // that gets it there. A watched game pauses at its end.
  function advance(dt) {
    const src = state.source;
    if (!state.playing || !state.visible || !src) return;
    const tier = el.tier.value;
    const want = tier === 'end' ? Infinity : state.idx + dt * stepsPerSecond * Number(tier);
    const last = src.reach(Math.floor(want));
    // A live game keeps the fraction of a step still to come; no game goes past its end.
    state.idx = want < last + 1 ? want : last;
    state.dirty = true;
    if (!src.live && current(state) === src.count - 1) setPlaying(false);
  }

  // A game the visitor played reached its end: the end card, the case's best, the
  // chapter's verdict.
  function ended(src) {
    state.ended = true;
    const k = src.count - 1;
    const game = { outcome: src.outcome, invaded: src.outcome === 'invasion', m: src.summary.goalChanges, d: src.summary.terminalDistance, t: src.at(k, 't') };
    if (src.live && !src.baselineWatch) {
      const r = best.record(el.speeds.value, state.trueGoal, game);
      endCard.show(game, r.best, r.isNew);
    }
    learn.ended(src, game);
  }

  function outcomeText(src, k) {
    const t = src.at(k, 't');
    if (state.waiting) return `t = 0.0 s · waiting for your first move · defender believes G${src.at(k, 'belief')}`;
    if (state.pose) return `Dragged: the invader at (${state.pose.xI.toFixed(1)}, ${state.pose.yI.toFixed(1)}), the defender at (${state.pose.xD.toFixed(1)}, ${state.pose.yD.toFixed(1)})`;
    if (!atEnd(state)) return `t = ${t.toFixed(1)} s · pretends G${src.at(k, 'goal')} · defender believes G${src.at(k, 'belief')}${state.playing ? '' : ' · paused'}`;
    const s = src.summary;
    const what = {
      invasion: `Invasion: the invader reached its true goal G${state.trueGoal}`,
      capture: 'Capture: the defender caught the invader',
      timeout: 'Timeout: nobody won',
    }[src.outcome];
    return `${what} at t = ${t.toFixed(1)} s. Goal changes m = ${s.goalChanges}, terminal distance ${s.terminalDistance.toFixed(3)} (1/d = ${(1 / s.terminalDistance).toFixed(4)}).`;
  }

  function render() {
    const t0 = performance.now();
    const src = state.source;
    const k = current(state);
    const row = posed(src.row(k));
    const end = atEnd(state);
    src.trail.count = state.pose ? 0 : k + 1;
    renderer.draw({
      info,
      goals: info.goals,
      trueGoal: state.trueGoal,
      row,
      trails: src.trail,
      time: src.at(k, 't'),
      outcome: end ? src.outcome : undefined,
      pretend: true,
      optimal: overlays.optimal(row),
    });
    timeline.update(k);
    posterior.update(src, k);
    overlays.rules(row);
    data.step = String(k);
    data.steps = String(src.count);
    const line = outcomeText(src, k);
    el.outcome.textContent = line;
    // Screen readers hear the line when it matters (start, pause, end) and otherwise at
    // most every LIVE_MS while the game runs.
    const nowMs = performance.now();
    if (!state.playing || end || nowMs - state.lastLive >= LIVE_MS) {
      if (el.live.textContent !== line) el.live.textContent = line;
      state.lastLive = nowMs;
    }
    if (end) {
      data.outcome = src.outcome;
      if (src.live) {
        data.goalChanges = String(src.summary.goalChanges);
        if (!src.baselineWatch) front.update(state.fronts, src.summary);
      }
      if (!state.ended) ended(src);
    } else delete data.outcome;
    learn.frame(src, k);
    perf.frames++;
    perf.drawMs += performance.now() - t0;
    data.drawMs = (perf.drawMs / perf.frames).toFixed(2);
    if (data.ready !== 'true') {
      data.firstFrameMs = performance.now().toFixed(0);
      data.ready = 'true';
      document.body.dataset.firstFrameMs = data.firstFrameMs;
      document.body.dataset.ready = 'true';
    }
  }

  function tick(now) {
    const dt = perf.lastNow ? Math.min((now - perf.lastNow) / 1000, 0.25) : 0;
    if (perf.lastNow && state.playing && state.visible && state.source && !atEnd(state)) {
      perf.rafN++;
      perf.rafSum += now - perf.lastNow;
      data.frameMs = (perf.rafSum / perf.rafN).toFixed(2);
    }
    perf.lastNow = now;
    try {
      advance(dt);
      if (state.dirty && (state.visible || state.firstFrame) && state.source) {
        state.firstFrame = false;
        state.dirty = false;
        render();
      }
    } catch (e) {
      showError(`The watch/play panel stopped: ${errorText(e)}`);
      return;
    }
    requestAnimationFrame(tick);
  }

  // Off-screen: nothing advances and nothing is drawn.
  new IntersectionObserver((entries) => {
    state.visible = entries[entries.length - 1].isIntersecting;
    data.visible = String(state.visible);
    if (state.visible) state.dirty = true;
  }).observe(el.field);
  new ResizeObserver(() => {
    renderer.resize();
    state.dirty = true;
  }).observe(el.field);

  // --- controls ------------------------------------------------------------------------

  // A new case chosen by the visitor: the chapter and any member chosen before are over.
  const fresh = () => {
    learn.open(0, { keep: true });
    state.custom = null;
    state.explicitMember = null;
    if (el.goal.value === 'random') state.seed = 1 + Math.floor(Math.random() * 2 ** 31);
    restart();
  };
  el.mode.addEventListener('change', () => {
    updateHelp();
    fresh();
  });
  for (const c of [el.speeds, el.goal, el.defender, el.input]) c.addEventListener('change', fresh);
  el.member.addEventListener('change', () => {
    if (el.member.value === 'custom') return;
    learn.open(0, { keep: true });
    state.custom = null;
    state.explicitMember = Number(el.member.value);
    restart();
  });
  el.play.addEventListener('click', () => {
    if (state.waiting) {
      begin();
      return;
    }
    if (state.source && !state.source.live && atEnd(state)) state.idx = 0;
    state.pose = null;
    setPlaying(!state.playing);
    state.dirty = true;
  });
  el.step.addEventListener('click', () => {
    const src = state.source;
    if (!src) return;
    setPlaying(false);
    if (state.waiting) {
      state.waiting = false;
      el.prompt.hidden = true;
      data.waiting = 'false';
    }
    if (src.live) {
      src.step();
      state.idx = src.count - 1;
    } else state.idx = Math.min(current(state) + 1, src.count - 1);
    state.dirty = true;
  });
  el.replay.addEventListener('click', () => {
    if (!state.source || state.source.live) {
      restart();
      return;
    }
    state.idx = 0;
    setPlaying(true);
    state.dirty = true;
  });
  el.tier.addEventListener('change', share.write);

  // From the evolve panel: watch that member.
  const speedNames = info.speedScenarios.map((s) => s.name);
  window.addEventListener('feint:watch', (e) => {
    const d = e.detail || {};
    const goal = Number(d.goal);
    const input = Number(d.input);
    if (!speedNames.includes(d.speeds) || ![1, 2, 3].includes(goal) || ![1, 2, 3].includes(input) || typeof d.genes !== 'string') {
      showError('feint:watch: the event does not name a valid case and member.');
      return;
    }
    // A chapter that sent it keeps its view; from the Evolve panel it is the sandbox's.
    if (!d.chapter) learn.open(0, { keep: true });
    state.custom = { speeds: d.speeds, goal, input, genes: d.genes, label: typeof d.label === 'string' ? d.label : 'from Evolve' };
    el.mode.value = 'watch';
    el.speeds.value = d.speeds;
    el.goal.value = String(goal);
    el.input.value = String(input);
    updateHelp();
    restart();
    if (!d.chapter) el.panel.scrollIntoView({ behavior: reducedMotion() ? 'auto' : 'smooth', block: 'start' });
  });
  window.addEventListener('feint:llp', (e) => {
    const d = e.detail || {};
    if (typeof d.json !== 'string' || typeof d.speeds !== 'string') return;
    try {
      loader.useLlp(d.speeds, d.json, d.label);
    } catch (e) {
      showError(`The rule base sent to the panel is not usable: ${errorText(e)}`);
      return;
    }
    if (d.speeds === el.speeds.value) restart();
  });

  window.__feintTrajectory = () => {
    const src = state.source;
    return src ? Array.from(src.rows.subarray(0, src.count * info.ROW.LEN)) : [];
  };
  window.__feintPosterior = () => (state.source ? Array.from(state.source.posteriors()) : []);

  // A link's view, or (without one) a first visit: chapter 1.
  let chapter = 1;
  try {
    chapter = share.read();
  } catch (e) {
    showError(`Could not read the link: ${errorText(e)}`);
  }
  // An edited link (or back and forward) is a new view state. share.write uses
  // replaceState, which fires no hashchange, so this only hears the visitor.
  window.addEventListener('hashchange', () => {
    if (!location.hash || location.hash === '#' || location.hash === data.hash) return;
    state.custom = null;
    say(el.notice, []);
    let n = 0;
    try {
      n = share.read();
    } catch (e) {
      showError(`Could not read the link: ${errorText(e)}`);
    }
    data.hashChanges = String(Number(data.hashChanges || 0) + 1);
    updateHelp();
    if (n !== learn.current) learn.open(n);
    else restart();
  });
  updateHelp();
  renderer.resize();
  // The chapter sets its view and starts its game; the sandbox starts the link's.
  if (chapter) learn.open(chapter);
  else {
    learn.open(0, { keep: true, quiet: true });
    restart();
  }
  requestAnimationFrame(tick);
}
