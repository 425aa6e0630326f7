// The playground: the section #play-panel of index.html, the page's one field. The
// guided chapters (www/learn/) and the sandbox's watch and play modes show their games on
// it. This file only wires the parts around its one state object (www/play/state.js):
//
//   load.js      the game the controls describe, and its source (source.js): a whole game
//                computed by the core (watch) or a PlayGame the visitor steps (play)
//   timeline.js  the pretended goal and the belief over time; scrubbing
//   front.js     the visitor's finished game on the case's fronts
//   overlays.js  the optimal strategy and the fuzzy rules firing (rules.js draws them)
//   view.js      the view (`state.view`, the core's ViewState) and its one table of controls
//   share.js     the view in the URL hash; copy link and embed code
//   controls.js  the sandbox's selects and the Play, Step and Replay buttons
//   input.js     keys and pointer in the play modes (a played game waits for the first)
//   drag.js      dragging a car while paused (the chapter on who can win; in the sandbox
//                the dropped cars are the next game's start)
//   endcard.js   the end card of a played game; best.js the case's best in localStorage
//   ../learn/    the chapters: which view each shows and its "try it"
//   defender.js  the defender's belief model, and so the fronts watched
//   posterior.js the Bayesian defender's posterior: bars beside the field, timeline band
//   start.js     where the game starts (the paper's, New start, a link's, a dropped car)
//   heldout.js   the shipped robust fronts, and how the watched invaders fare on unseen
//                starts (in a worker, heldout-worker.js: the core's `feint robustness`)
//   watchfront.js the front the watched invader comes from, the member watched ringed
//   frame.js     one frame drawn: the field, timeline, posterior, status line, timing
//   events.js    what the Evolve and Train panels send it
//
// Contract with the e2e tests (xtask/src/e2e/play_tests.rs), on #play-panel's dataset:
//   ready 'true' once a first frame is drawn; mode; speeds; goal; input; member
//   front: 'paper' | 'robust', the front the watched evolved invader comes from
//   heldOut: 'pending' | 'done' | 'error' while #pl-heldout judges on unseen starts;
//   heldOutMs the wall time of that judging (a cached judgement takes none)
//   defender (canonical, as the core writes it); evolvedAgainst (the watched front's
//   defender, watching an evolved invader); posterior (at the row on screen, 4 decimals)
//   start: the game's start as `feint play --start` reads it ('paper' for the test start)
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
//   document.body.dataset.firstFrameMs: the same first frame, for the page (www/main.js)
//   window.__feint (www/lib/hooks.js): trajectory() the watched game's rows, flat (9 per
//   row); rules() the rules overlay's data at the instant drawn (RuleView.at); posterior()
//   the posteriors so far, flat (3 per row; [] if none); heldOut() #pl-heldout's
//   judgements, [{front, member, invasion_rate, ci95, ...}] (`feint robustness --json`'s keys)
// Events: listens for 'feint:watch' {speeds, goal, input, genes, label} (www/lab/) and
// 'feint:llp' {speeds, json, label} (the trained LLP replaces the shipped one).

import { createRenderer } from '../draw.js';
import { $, errorText, showError as say } from '../lib/dom.js';
import { hooks } from '../lib/hooks.js';
import { createState, current, atEnd } from './state.js';
import { createLoader } from './load.js';
import { createTimeline } from './timeline.js';
import { createFrontFigure } from './front.js';
import { createOverlays } from './overlays.js';
import { createShare } from './share.js';
import { createView } from './view.js';
import { createInput } from './input.js';
import { createDrag } from './drag.js';
import { createEndCard } from './endcard.js';
import { createBest } from './best.js';
import { createLearn } from '../learn/learn.js';
import { createDefender } from './defender.js';
import { createPosteriorBars } from './posterior.js';
import { createStart } from './start.js';
import { createFrame } from './frame.js';
import { createHeldOut } from './heldout.js';
import { createWatchFront } from './watchfront.js';
import { listenForPanels } from './events.js';
import { wireControls } from './controls.js';

const HELP = {
  watch:
    "Watch: the invader (vermillion) pretends to head for the goal at the end of its dashed line; the defender (blue) defends the goal ringed in purple, the one it believes in (the paper's defender: the goal the invader has most recently approached fastest). Drag the timeline to scrub.",
  steer: 'Steer the invader: ← → or A / D, or hold the pointer (or a finger) on the field to steer toward it. Reach your true goal without being caught. The game starts on your first input; Space pauses.',
  hlp: 'Be the higher-level policy: press 1, 2 or 3 (or tap a goal) to choose the goal you pretend to head for; the learned controller drives there. The game starts on your first input; Space pauses.',
};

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
    newStart: $('pl-new-start'),
    paperStart: $('pl-paper-start'),
    frontKind: $('pl-front-kind'),
    shareText: $('pl-share-text'),
    policyNote: $('policy-note'),
  });
  const data = el.panel.dataset;
  // The waiting game's prompt names the mode's own first input (index.html's: steering).
  const steerPrompt = el.prompt.textContent;
  const state = createState(info);
  const renderer = createRenderer(el.field);
  const stepsPerSecond = 1 / info.dt;
  const perf = { rafN: 0, rafSum: 0, lastNow: 0 };
  // The playground's parts, filled in below once they exist (a frame draws some).
  const parts = {};
  const { render, poseOf } = createFrame(el, state, renderer, info, parts);
  const R = info.ROW;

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
    parts.share.write();
    if (data.ready === 'true') render();
  };
  // The parts below call each other: through `parts`, filled in once they all exist.
  function restart() {
    parts.loader.load();
  }
  const best = createBest(notify);

  const defender = createDefender(el.defender, info);
  const posterior = createPosteriorBars($('pl-posterior'), data);
  const view = createView(el, state, defender);
  const share = createShare(el, state, view, { notify, showError });
  const overlays = createOverlays(el, state, { showError, changed: redraw });
  const front = createFrontFigure(el.frontFig, el.front);
  const heldOut = createHeldOut($('pl-heldout'), data);
  // A point of the watched front clicked: watch that member.
  const watchFront = createWatchFront($('pl-watch-front-fig'), $('pl-watch-front'), $('pl-watch-front-cap'), (k) => {
    el.member.value = String(k);
    el.member.dispatchEvent(new Event('change'));
  });
  const input = createInput(el, state, renderer, {
    togglePause: () => setPlaying(!state.playing),
    begin,
  });
  const start = createStart(el, state, { restart, notify });
  // In the sandbox a car dropped while paused sets the next game's start.
  const sandboxDrag = () => state.view.learn === 0 && !!state.source && !state.waiting;
  createDrag(el.field, renderer, info, {
    enabled: () => (!!parts.learn.dragging || sandboxDrag()) && !state.playing,
    pose: () => state.pose || poseOf(state.source ? state.source.row(current(state)) : null),
    moved(p) {
      state.pose = p;
      state.dirty = true;
    },
    dropped(p) {
      state.pose = p;
      state.dirty = true;
      if (parts.learn.dragging) {
        parts.learn.dropped(p);
        return;
      }
      // The cars where they were dropped, with their headings on screen; it waits, paused.
      state.view.start = start.fromPose(state.source.row(current(state)), p, R);
      state.holdPaused = true;
      restart();
    },
  });
  const timeline = createTimeline(el.timeline, state, (k) => {
    state.idx = k;
    setPlaying(false);
    state.dirty = true;
  });
  const loader = createLoader(el, state, {
    view,
    start,
    defender,
    overlays,
    front,
    heldOut,
    watchFront,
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
      parts.endCard.hide();
      setPlaying(!state.waiting && !reducedMotion() && !parts.learn.still && !state.holdPaused);
      state.holdPaused = false;
      el.prompt.hidden = !state.waiting;
      data.waiting = String(state.waiting);
      if (state.waiting) best.check();
      showError('');
      share.write();
      state.firstFrame = true;
      state.dirty = true;
      parts.learn.started(src);
    },
  });
  const endCard = createEndCard(el, {
    again: () => {
      restart();
      el.field.focus();
    },
    watch: () => {
      parts.learn.open(0);
      view.set({ mode: 'watch', input: 1, goal: state.view.goal || state.trueGoal, member: null, tier: '4' });
      updateHelp();
      restart();
    },
  });
  const learn = createLearn({
    el,
    state,
    view,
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
  Object.assign(parts, { overlays, timeline, posterior, front, learn, ended, share, loader, endCard });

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
    const mode = state.view.mode;
    el.panel.classList.toggle('pl-playing-mode', mode !== 'watch');
    el.help.textContent = HELP[mode];
    el.prompt.textContent = mode === 'hlp' ? 'Press 1, 2, 3 or tap a goal to start' : steerPrompt;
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
    const tier = state.view.tier;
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
      const r = best.record(state.view.speeds, state.trueGoal, game);
      endCard.show(game, r.best, r.isNew);
    }
    learn.ended(src, game);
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

  wireControls(el, state, { learn, restart, setPlaying, begin, updateHelp, write: share.write });

  listenForPanels(el, state, info, { view, learn, loader, restart, updateHelp, showError, reducedMotion });

  hooks.trajectory = () => {
    const src = state.source;
    return src ? Array.from(src.rows.subarray(0, src.count * info.ROW.LEN)) : [];
  };
  hooks.posterior = () => (state.source ? Array.from(state.source.posteriors()) : []);
  hooks.heldOut = () => heldOut.judgements();

  // A link's view, or (without one) a first visit: chapter 1.
  let chapter = 1;
  try {
    chapter = share.read();
  } catch (e) {
    showError(`Could not read the link: ${errorText(e)}`);
  }
  // An edited link (or back and forward) is a new view state. share.write uses
  // replaceState, which fires no hashchange, so this only hears the visitor.
  function followLink() {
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
  }
  window.addEventListener('hashchange', followLink);
  updateHelp();
  renderer.resize();
  // The chapter sets its view and starts its game; the sandbox starts the link's.
  if (chapter) learn.open(chapter);
  else {
    learn.open(0, { keep: true, quiet: true });
    restart();
  }
  requestAnimationFrame(tick);

  // What a page embedding this one may ask for (www/play/embed-host.js).
  return { state, setPlaying, begin, restart, followLink };
}
