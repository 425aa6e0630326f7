// The visitor's controls in the play modes: steering (← → or A/D, or holding the pointer
// or a finger on the field to steer toward it) and, being the higher-level policy, the
// goal to pretend (keys 1/2/3, or tapping a goal). Space pauses (a watched game too, on
// the focused field). A game that waits for the visitor starts on the first of these
// (`begin()`). Nothing here steps the game: the live source asks `steer(row)` and reads
// `pretend` at each step.

/**
 * `renderer` maps a pointer to the field (www/draw.js toField); `togglePause()` is Space;
 * `begin()` starts a waiting game.
 */
export function createInput(el, state, renderer, { togglePause, begin }) {
  const { info } = state;
  const R = info.ROW;
  const keys = { left: false, right: false };
  let target = null; // [x, y] in field units while the pointer steers
  const input = { pretend: 1 };

  const live = () => state.source && state.source.live;
  const hlpMode = () => state.view.mode === 'hlp';

  /**
   * The steering angle for the car in `row` (radians, within the core's limit): full lock
   * while a key is held, else toward the pointer, proportionally; 0 without either.
   */
  input.steer = (row) => {
    const max = info.maxSteer;
    if (keys.left !== keys.right) return keys.left ? max : -max;
    if (!target) return 0;
    const want = Math.atan2(target[1] - row[R.yI], target[0] - row[R.xI]);
    let e = want - row[R.hI];
    e = Math.atan2(Math.sin(e), Math.cos(e));
    return Math.max(-max, Math.min(max, 3 * e));
  };

  const typing = (t) => t && /^(INPUT|SELECT|TEXTAREA|BUTTON)$/.test(t.tagName);
  document.addEventListener('keydown', (e) => {
    if (typing(e.target) || !state.visible) return;
    // A watched game has no player: Space on the focused field pauses and plays it (the
    // chapters show no Play button, and reduced motion starts it paused).
    if (!live()) {
      if (e.key === ' ' && e.target === el.field && state.source) {
        togglePause();
        e.preventDefault();
      }
      return;
    }
    const k = e.key;
    if (k === 'ArrowLeft' || k === 'a' || k === 'A') keys.left = true;
    else if (k === 'ArrowRight' || k === 'd' || k === 'D') keys.right = true;
    else if (hlpMode() && (k === '1' || k === '2' || k === '3')) input.pretend = Number(k);
    else if (k === ' ') {
      if (state.waiting) begin();
      else togglePause();
      e.preventDefault();
      return;
    } else return;
    begin();
    e.preventDefault();
  });
  document.addEventListener('keyup', (e) => {
    const k = e.key;
    if (k === 'ArrowLeft' || k === 'a' || k === 'A') keys.left = false;
    if (k === 'ArrowRight' || k === 'd' || k === 'D') keys.right = false;
  });

  const fieldPoint = (e) => renderer.toField(e.clientX, e.clientY, info.size);
  el.field.addEventListener('pointerdown', (e) => {
    if (!live()) return;
    const p = fieldPoint(e);
    if (hlpMode()) {
      const d = ([x, y]) => Math.hypot(x - p[0], y - p[1]);
      let best = 0;
      info.goals.forEach((g, i) => {
        if (d(g) < d(info.goals[best])) best = i;
      });
      input.pretend = best + 1;
      begin();
    } else {
      begin();
      target = p;
      try {
        el.field.setPointerCapture(e.pointerId);
      } catch {
        /* a synthetic pointer */
      }
    }
    e.preventDefault();
  });
  el.field.addEventListener('pointermove', (e) => {
    if (target) target = fieldPoint(e);
  });
  const release = () => {
    target = null;
  };
  el.field.addEventListener('pointerup', release);
  el.field.addEventListener('pointercancel', release);

  return input;
}
