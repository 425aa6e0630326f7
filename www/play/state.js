// The playground's one state object: the game on screen and how it is viewed. The
// panel's modules (source, timeline, front figure, share, input, drag, overlays, loader)
// read and write it; www/play/play.js only wires them.

import { defaultView } from './view.js';

export function createState(info) {
  return {
    info,
    /** The view, the core's ViewState (www/play/view.js): what the link keeps. */
    view: defaultView(),
    /** The game on screen (www/play/source.js), null until the first one loads. */
    source: null,
    /** The row on screen: a float while playing, so slow tiers move by fractions. */
    idx: 0,
    /** The true goal of the game on screen, 1-based. */
    trueGoal: 2,
    playing: true,
    /** A played game waiting for the visitor's first input. */
    waiting: false,
    /** The game on screen reached its end and the end was handled. */
    ended: false,
    /** When the screen readers' line last changed, ms. */
    lastLive: 0,
    /** Whether the field is on screen (nothing advances or draws off-screen). */
    visible: true,
    /** Something changed since the last frame was drawn. */
    dirty: true,
    /** A new game's first frame is drawn even off-screen (never a stale game). */
    firstFrame: true,
    /** A member sent from Evolve ('feint:watch'): {speeds, goal, input, genes, label}. */
    custom: null,
    /** The case's shipped fronts, objectives per input set, for the front figure. */
    fronts: null,
    /** Fetches `fronts` for the game on screen, until called (www/play/load.js). */
    loadFronts: null,
    /** The cars where the visitor is dragging them, {xI, yI, xD, yD}; null when not. */
    pose: null,
    /** The next game starts paused (its start was just set by dragging a car). */
    holdPaused: false,
    /** Games started (the e2e contract's dataset.games). */
    games: 0,
  };
}

/** The row on screen, a whole index into the source. */
export function current(state) {
  const n = state.source ? state.source.count : 0;
  return Math.min(Math.floor(state.idx), Math.max(n - 1, 0));
}

/** Whether the row on screen is the game's last and the outcome is known. */
export function atEnd(state) {
  const s = state.source;
  return !!(s && s.outcome && current(state) === s.count - 1);
}
