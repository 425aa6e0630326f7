// The playground's view, `state.view`: the core's ViewState (src/viewstate.rs) as the
// page holds it, {learn, mode, speeds, goal, input, member, tier, seed, defender, start,
// front, hide, show}, with `goal` 0 for a random goal and `member`, `start` null when
// unset. The link (share.js), the chapters (www/learn/), the end card and the loader read
// and write it, never a control.
//
// One table binds each key to its control both ways: `set` shows a value on the control,
// `get` reads the visitor's choice back. A change on a bound control is copied into
// `state.view` before any other listener hears it (a capturing listener), so a handler
// of the control's `change` already reads the new view. A key without a control (the
// chapter, the seed, the start) lives in `state.view` alone; the member select is filled
// by the loader (load.js), which shows `view.member` itself.

import { parseViewState, viewInfo } from '../pkg/feint.js';

const OVERLAYS = ['optimal', 'rules'];
/** The panel's parts `hide=` can hide, besides `page` (the rest of the page). */
export const PANEL_PARTS = ['controls', 'legend', 'timeline', 'info'];

/** The core's default view (a link with no key but the version). */
export function defaultView() {
  return parseViewState(`#v=${viewInfo().version}`).state;
}

/**
 * `el` holds the panel's controls, `state.view` the view; `defender` is the defender
 * select's handle (www/play/defender.js). Returns {set(partial), show(keys)}.
 */
export function createView(el, state, defender) {
  const select = (control, parse = String, format = String) => ({
    controls: [control],
    get: () => parse(control.value),
    set: (v) => {
      control.value = format(v);
    },
  });
  const box = (name) => document.getElementById(`pl-${name}`);
  const boxes = OVERLAYS.map(box).filter(Boolean);
  const TABLE = {
    learn: null, // the chapter bar, www/learn/learn.js
    mode: select(el.mode),
    speeds: select(el.speeds),
    goal: select(
      el.goal,
      (v) => (v === 'random' ? 0 : Number(v)),
      (g) => (g === 0 ? 'random' : String(g))
    ),
    input: select(el.input, Number),
    // Filled by the loader with the front's members; the visitor's choice comes back.
    member: { controls: [el.member], get: () => (/^\d+$/.test(el.member.value) ? Number(el.member.value) : state.view.member), set: null },
    tier: select(el.tier),
    seed: null, // the random goal's seed
    defender: { controls: [el.defender], get: () => defender.value(), set: (spec) => defender.set(spec) },
    start: null, // www/play/start.js
    front: select(el.frontKind),
    hide: {
      controls: [],
      get: null,
      set: (names) => {
        for (const n of PANEL_PARTS) el.panel.classList.toggle(`pl-hide-${n}`, names.includes(n));
        document.body.classList.toggle('pl-hide-page', names.includes('page'));
      },
    },
    show: {
      controls: boxes,
      get: () => OVERLAYS.filter((n) => box(n) && box(n).checked),
      set: (names) => {
        for (const b of boxes) b.checked = names.includes(b.id.slice(3));
      },
    },
  };
  // The table binds exactly the keys the core's view state has.
  const keys = viewInfo().keys;
  const missing = keys.filter((k) => !(k in TABLE));
  const extra = Object.keys(TABLE).filter((k) => !keys.includes(k));
  if (missing.length || extra.length) throw new Error(`the view table does not match the core's view state (missing: ${missing.join(', ') || 'none'}; not in the core: ${extra.join(', ') || 'none'})`);

  const byControl = new Map();
  for (const [key, b] of Object.entries(TABLE)) for (const c of (b && b.controls) || []) if (c) byControl.set(c, key);
  document.addEventListener(
    'change',
    (e) => {
      const key = byControl.get(e.target);
      if (key) state.view[key] = TABLE[key].get();
    },
    true
  );

  /** Show `keys` of `state.view` on their controls (all bound keys by default). */
  function show(which = keys) {
    for (const k of which) {
      const b = TABLE[k];
      if (b && b.set) b.set(state.view[k]);
    }
  }

  /** Change the view: `partial`'s keys into `state.view`, then onto their controls. */
  function set(partial) {
    Object.assign(state.view, partial);
    show(Object.keys(partial));
  }

  return { set, show };
}
