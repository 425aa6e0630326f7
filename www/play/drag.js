// Dragging a car while the game is paused: pointer (mouse, pen, finger) or keys on the
// focused field (arrows move the invader, Shift + arrows the defender, one unit a press).
// Nothing here knows the game: `pose()` is the cars' positions on screen, {xI, yI, xD, yD}
// in field units; `moved(pose)` is called while dragging, `dropped(pose)` once a drag or
// a key press ends. `enabled()` says whether dragging is on (paused, and the view wants
// it). Used by the chapter on who can win; any view that sets a start can reuse it.

const GRAB = 3; // field units: how near a car a press must be to pick it up

export function createDrag(canvas, renderer, info, { enabled, pose, moved, dropped }) {
  let dragging = null; // 'I' | 'D'
  const clamp = (v) => Math.max(0, Math.min(info.size, v));
  const at = (e) => renderer.toField(e.clientX, e.clientY, info.size);

  canvas.addEventListener('pointerdown', (e) => {
    if (!enabled()) return;
    const p = at(e);
    const q = pose();
    const dI = Math.hypot(p[0] - q.xI, p[1] - q.yI);
    const dD = Math.hypot(p[0] - q.xD, p[1] - q.yD);
    if (Math.min(dI, dD) > GRAB) return;
    dragging = dI <= dD ? 'I' : 'D';
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      /* a synthetic pointer */
    }
    e.preventDefault();
    e.stopImmediatePropagation();
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    const p = at(e);
    const q = { ...pose() };
    q[`x${dragging}`] = clamp(p[0]);
    q[`y${dragging}`] = clamp(p[1]);
    moved(q);
  });
  const end = () => {
    if (!dragging) return;
    dragging = null;
    dropped(pose());
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);

  const STEP = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
  canvas.addEventListener('keydown', (e) => {
    if (!enabled() || !STEP[e.key]) return;
    const car = e.shiftKey ? 'D' : 'I';
    const q = { ...pose() };
    q[`x${car}`] = clamp(q[`x${car}`] + STEP[e.key][0]);
    q[`y${car}`] = clamp(q[`y${car}`] + STEP[e.key][1]);
    moved(q);
    dropped(q);
    e.preventDefault();
    e.stopImmediatePropagation();
  });

  return { get dragging() { return !!dragging; } };
}
