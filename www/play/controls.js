// The sandbox's controls on the playground (#pl-mode, #pl-speeds, #pl-goal,
// #pl-defender, #pl-input, #pl-front-kind, #pl-member, #pl-tier and the Play, Step and
// Replay buttons). The view table (www/play/view.js) has already copied a changed
// control into `state.view` when these handlers run; they start the game it describes.

import { current, atEnd } from './state.js';

/**
 * `el` holds the panel's controls, `state` its state; `learn` the chapters, `restart()`
 * loads the view's game, `setPlaying(p)`, `begin()` (a waiting game starts),
 * `updateHelp()` and `write()` (the link follows the view).
 */
export function wireControls(el, state, { learn, restart, setPlaying, begin, updateHelp, write }) {
  const data = el.panel.dataset;
  // A new case chosen by the visitor: the chapter and any member chosen before are over.
  const fresh = () => {
    learn.open(0, { keep: true });
    state.custom = null;
    state.view.member = null;
    if (state.view.goal === 0) state.view.seed = 1 + Math.floor(Math.random() * 2 ** 31);
    restart();
  };
  el.mode.addEventListener('change', () => {
    updateHelp();
    fresh();
  });
  for (const c of [el.speeds, el.goal, el.defender, el.input]) c.addEventListener('change', fresh);
  // Another front: its default member (the Table 3 selection, or the robust front's best).
  el.frontKind.addEventListener('change', () => {
    learn.open(0, { keep: true });
    state.custom = null;
    state.view.member = null;
    restart();
  });
  el.member.addEventListener('change', () => {
    if (el.member.value === 'custom') return;
    learn.open(0, { keep: true });
    state.custom = null;
    restart();
  });
  el.play.addEventListener('click', () => {
    if (state.waiting) {
      begin();
      return;
    }
    if (state.source && !state.source.live && atEnd(state)) state.idx = 0;
    state.pose = null;
    setPlaying(!state.playing);
    state.dirty = true;
  });
  el.step.addEventListener('click', () => {
    const src = state.source;
    if (!src) return;
    setPlaying(false);
    if (state.waiting) {
      state.waiting = false;
      el.prompt.hidden = true;
      data.waiting = 'false';
    }
    if (src.live) {
      src.step();
      state.idx = src.count - 1;
    } else state.idx = Math.min(current(state) + 1, src.count - 1);
    state.dirty = true;
  });
  el.replay.addEventListener('click', () => {
    if (!state.source || state.source.live) {
      restart();
      return;
    }
    state.idx = 0;
    setPlaying(true);
    state.dirty = true;
  });
  el.tier.addEventListener('change', write);
}
