// A source of trajectory rows, in one shape for a game computed whole (watch) and a game
// stepped as it is shown (play, and the page's own field at the top): the rows of
// `feint play --json` (the core's row layout, `info.ROW`), the cars' trails for
// www/draw.js, and the outcome once known. Whoever shows a source only asks it to
// `reach(k)` a row and reads rows; only a live source takes steps to get there.

/**
 * The common part: room for a whole game's rows (`info.maxSteps + 1`) and both trails.
 * `live` sources grow it one row at a time.
 */
function rowsOf(info) {
  const maxRows = info.maxSteps + 1;
  const R = info.ROW;
  const rows = new Float64Array(R.LEN * maxRows);
  const trail = { invader: new Float64Array(2 * maxRows), defender: new Float64Array(2 * maxRows), count: 0 };
  const src = {
    rows,
    count: 0,
    trail,
    /** The game's outcome ('capture' | 'invasion' | 'timeout') once known, else undefined. */
    outcome: undefined,
    /** {goalChanges, terminalDistance, objectives: [m, 1/d]} once the outcome is known. */
    summary: null,
    /** Row k (a view into the buffer, LEN values). */
    row(k) {
      return rows.subarray(k * R.LEN, (k + 1) * R.LEN);
    },
    /** Column `name` ('t', 'xI', …) of row k. */
    at(k, name) {
      return rows[k * R.LEN + R[name]];
    },
    /** Append one row (LEN values) and its trail points. */
    push(row) {
      const k = src.count;
      rows.set(row, k * R.LEN);
      trail.invader[2 * k] = row[R.xI];
      trail.invader[2 * k + 1] = row[R.yI];
      trail.defender[2 * k] = row[R.xD];
      trail.defender[2 * k + 1] = row[R.yD];
      src.count = k + 1;
    },
  };
  return src;
}

/**
 * A game computed whole by the core (`watchGame`'s result): every row is known, so
 * `reach` has nothing to do.
 */
export function recordedSource(info, result) {
  const src = rowsOf(info);
  const L = info.ROW.LEN;
  const flat = result.trajectory;
  for (let k = 0; k + L <= flat.length; k += L) src.push(flat.subarray ? flat.subarray(k, k + L) : flat.slice(k, k + L));
  return Object.assign(src, {
    live: false,
    outcome: result.outcome,
    summary: { goalChanges: result.goalChanges, terminalDistance: result.terminalDistance, objectives: result.objectives },
    reach() {
      return src.count - 1;
    },
    step() {
      return false;
    },
    free() {},
  });
}

/**
 * A game stepped as it is shown: `game` is a wasm `PlayGame` (src/web/play.rs), and
 * `next(game, src)` takes one step of it and returns the new row (what the invader does is
 * the caller's: a visitor steering, a visitor being the HLP, the non-deceptive invader).
 */
export function liveSource(info, game, next) {
  const src = rowsOf(info);
  src.push(game.row());
  function finish() {
    src.outcome = game.outcome;
    const o = game.objectives();
    src.summary = { goalChanges: game.goalChanges, terminalDistance: game.distance, objectives: [o[0], o[1]] };
  }
  return Object.assign(src, {
    live: true,
    game,
    /** One step; false once the game is over. */
    step() {
      if (src.outcome || game.outcome) return false;
      src.push(next(game, src));
      if (game.outcome) finish();
      return true;
    },
    /** Step until row k exists or the game ends; the last row's index. */
    reach(k) {
      while (src.count - 1 < k && src.step()) {
        /* one more step */
      }
      return src.count - 1;
    },
    free() {
      game.free();
    },
  });
}
