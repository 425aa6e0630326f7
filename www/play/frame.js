// One frame of the playground's field: the row on screen drawn (with any dragged cars),
// the timeline, the posterior, the overlays and the status line (and its throttled copy
// for screen readers), the end of a game noticed, and the frame's timing on the panel's
// dataset (drawMs, firstFrameMs, ready). play.js decides when a frame is due.
import { current, atEnd } from './state.js';
import { mark } from '../lib/marks.js';
import { t, num } from '../lib/i18n.js';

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
    const time = src.at(k, 't');
    const f1 = (x) => num(x, 1);
    if (state.waiting) return t('status.waiting', { time: f1(0), belief: `G${src.at(k, 'belief')}` });
    if (state.pose) return t('status.dragged', { xI: f1(state.pose.xI), yI: f1(state.pose.yI), xD: f1(state.pose.xD), yD: f1(state.pose.yD) });
    if (!atEnd(state)) return t(state.playing ? 'status.playing' : 'status.paused', { time: f1(time), goal: `G${src.at(k, 'goal')}`, belief: `G${src.at(k, 'belief')}` });
    const s = src.summary;
    return t(`status.end.${src.outcome}`, { goal: `G${state.trueGoal}`, time: f1(time), m: s.goalChanges, d: num(s.terminalDistance, 3), inverse: num(1 / s.terminalDistance, 4) });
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
