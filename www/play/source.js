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
  const nGoals = info.goals.length;
  // The defender's posterior per row (nGoals values), for a belief model that keeps one.
  let post = null;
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
    /** The defender's posterior at row k (nGoals values), or null when it keeps none. */
    posteriorAt(k) {
      return post && k < src.count ? post.subarray(k * nGoals, (k + 1) * nGoals) : null;
    },
    /** The posteriors of all rows so far, flat (empty when the defender keeps none). */
    posteriors() {
      return post ? post.subarray(0, src.count * nGoals) : new Float64Array(0);
    },
    /**
     * Append one row (LEN values), its trail points, and the posterior at it (nGoals
     * values; empty or absent when the defender keeps none).
     */
    push(row, posterior) {
      const k = src.count;
      if (posterior && posterior.length === nGoals) {
        if (!post) post = new Float64Array(nGoals * maxRows);
        post.set(posterior, k * nGoals);
      }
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
  const post = result.posterior || [];
  const n = info.goals.length;
  const slice = (a, from, to) => (a.subarray ? a.subarray(from, to) : a.slice(from, to));
  for (let k = 0, j = 0; k + L <= flat.length; k += L, j += n) src.push(slice(flat, k, k + L), post.length ? slice(post, j, j + n) : null);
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
  src.push(game.row(), game.posterior());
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
      src.push(next(game, src), game.posterior());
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
