// The playground's one state object: the game on screen and how it is viewed. The
// panel's modules (source, timeline, front figure, share, input, drag, overlays, loader)
// read and write it; www/play/play.js only wires them.

export function createState(info) {
  return {
    info,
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
    /** The cars where the visitor dragged them, {xI, yI, xD, yD}, or null. */
    pose: null,
    /** When the screen readers' line last changed, ms. */
    lastLive: 0,
    /** Whether the field is on screen (nothing advances or draws off-screen). */
    visible: true,
    /** Something changed since the last frame was drawn. */
    dirty: true,
    /** A new game's first frame is drawn even off-screen (never a stale game). */
    firstFrame: true,
    // The view, as the link keeps it (www/play/share.js).
    /** The random goal's seed. */
    seed: 1,
    /** Parts hidden by the link's hide=. */
    hidden: [],
    /** A front member chosen by the visitor or the link; null = the Table 3 selection. */
    explicitMember: null,
    /** A member sent from Evolve ('feint:watch'): {speeds, goal, input, genes, label}. */
    custom: null,
    /** The case's shipped fronts, objectives per input set, for the front figure. */
    fronts: null,
    /** The game's start as `feint play --start` reads it; null: the paper's test start. */
    start: null,
    /** The cars where the visitor is dragging them, {xI, yI, xD, yD}; null when not. */
    pose: null,
    /** The next game starts paused (its start was just set by dragging a car). */
    holdPaused: false,
    /** The chapter on screen (www/learn/), 0 for the sandbox. */
    learn: 0,
    /** The link's or the picker's language (lang=); null: the browser's. */
    lang: null,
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
