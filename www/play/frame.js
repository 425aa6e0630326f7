// One frame of the playground's field: the row on screen drawn (with any dragged cars),
// the timeline, the posterior, the overlays and the status line (and its throttled copy
// for screen readers), the end of a game noticed, and the frame's timing on the panel's
// dataset (drawMs, firstFrameMs, ready). play.js decides when a frame is due.
import { current, atEnd } from './state.js';
import { mark } from '../lib/marks.js';

// The line for screen readers (#pl-live) changes at most this often while a game runs.
const LIVE_MS = 3000;

// `parts` holds the playground's other parts (overlays, timeline, posterior, front, learn,
// ended); play.js fills it once they exist, before the first frame.
export function createFrame(el, state, renderer, info, parts) {
  const data = el.panel.dataset;
  const perf = { frames: 0, drawMs: 0 };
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
    if (state.loadFronts && !state.waiting) state.loadFronts();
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
      optimal: parts.overlays.optimal(row),
    });
    parts.timeline.update(k);
    parts.posterior.update(src, k);
    parts.overlays.rules(row);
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
        if (!src.baselineWatch) parts.front.update(state.fronts, src.summary);
      }
      if (!state.ended) parts.ended(src);
    } else delete data.outcome;
    parts.learn.frame(src, k);
    perf.frames++;
    perf.drawMs += performance.now() - t0;
    data.drawMs = (perf.drawMs / perf.frames).toFixed(2);
    if (data.ready !== 'true') {
      data.firstFrameMs = performance.now().toFixed(0);
      data.ready = 'true';
      document.body.dataset.firstFrameMs = data.firstFrameMs;
      mark('field-drawn');
      mark('first-frame');
    }
  }

  return { render, poseOf };
}
