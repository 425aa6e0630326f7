// The guided chapters (#learn in index.html): a few sentences, the one field and one or
// two controls each, ending with a "try it" that judges what the visitor did; then the
// sandbox. The chapter on screen is `learn=N` of the view state (src/viewstate.rs owns
// the key); prev/next, the progress dots and the arrow keys on them move between chapters.
// Each chapter is one module here, `{title, html, enter(ctx)}`: `enter` sets the field's
// view through `ctx.setView` and returns the hooks it needs (started, frame, ended,
// dropped, leave).

import { viewInfo } from '../pkg/feint.js';
import { $ } from '../lib/dom.js';
import race from './race.js';
import whoWins from './who-wins.js';
import belief from './belief.js';
import feint from './feint.js';
import evolution from './evolution.js';
import beyond from './beyond.js';

export const CHAPTERS = [race, whoWins, belief, feint, evolution, beyond];

/**
 * `api`: the playground's parts a chapter may use: `el`, `state`, `view` (the view
 * table, www/play/view.js), `info`, `renderer`,
 * `restart()`, `updateHelp()`, `setPlaying(p)`, `showError(text)`, `write()` (the link
 * follows the view), `redraw()`.
 */
export function createLearn(api) {
  const { el, state, view } = api;
  if (CHAPTERS.length !== viewInfo().chapters) throw new Error(`the page has ${CHAPTERS.length} chapters, the core's view state ${viewInfo().chapters}`);
  const data = el.panel.dataset;
  const box = $('learn');
  const title = $('learn-title');
  const body = $('learn-body');
  const control = $('learn-control');
  const tryLine = $('learn-try');
  const dotsBox = $('learn-dots');
  const prev = $('learn-prev');
  const next = $('learn-next');
  const back = $('learn-back');
  let hooks = {};

  const dots = [...CHAPTERS.map((c, i) => [i + 1, `${i + 1}`, `Chapter ${i + 1}: ${c.title}`]), [0, 'Sandbox', 'The sandbox: watch, play, evolve and train']].map(([n, text, label]) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = n ? 'learn-dot' : 'learn-dot learn-dot-sandbox';
    b.textContent = text;
    b.setAttribute('aria-label', label);
    b.addEventListener('click', () => open(n));
    dotsBox.append(b);
    return b;
  });

  const learn = {
    /** The chapter on screen, 0 in the sandbox. */
    current: 0,
    /** Whether the visitor may drag the cars (while paused). */
    dragging: false,
    /** Whether a watched game starts paused. */
    still: false,
    open,
    started: (src) => hooks.started && hooks.started(src),
    frame: (src, k) => hooks.frame && hooks.frame(src, k),
    ended: (src, game) => hooks.ended && hooks.ended(game, src),
    dropped: (pose) => hooks.dropped && hooks.dropped(pose),
  };

  /** Show the chapter's verdict on what the visitor did. */
  function judge(ok, text) {
    data.learnTry = ok ? 'success' : 'failure';
    tryLine.textContent = `${ok ? 'Yes!' : 'Not yet.'} ${text}`;
    tryLine.className = `learn-try ${ok ? 'learn-ok' : 'learn-no'}`;
  }

  /** Set the field's view: {mode, speeds, goal, input, member, tier, show, custom,
   * defender} (without `defender`, the paper's: the first the core lists). */
  function setView(v) {
    view.set({
      mode: v.mode,
      defender: v.defender ?? api.info.defenders[0].spec,
      speeds: v.speeds,
      goal: v.goal,
      input: v.input ?? 0,
      tier: v.tier ?? (v.mode === 'watch' ? '4' : '1'),
      member: v.member ?? null,
      show: v.show ?? [],
    });
    state.custom = v.custom ?? null;
    api.updateHelp();
    api.restart();
  }

  function open(n, { keep = false } = {}) {
    if (hooks.leave) hooks.leave();
    hooks = {};
    const was = learn.current;
    learn.current = n;
    state.view.learn = n;
    data.learn = String(n);
    delete data.learnTry;
    tryLine.textContent = '';
    tryLine.className = 'learn-try';
    learn.dragging = false;
    learn.still = false;
    el.panel.classList.toggle('learn-on', n > 0);
    el.panel.classList.remove('learn-timeline', 'learn-front');
    dots.forEach((d, i) => {
      const on = (i + 1) % dots.length === n;
      if (on) d.setAttribute('aria-current', 'step');
      else d.removeAttribute('aria-current');
    });
    prev.disabled = n <= 1;
    next.disabled = n === 0;
    next.textContent = n === CHAPTERS.length ? 'Sandbox →' : '→';
    next.setAttribute('aria-label', n === CHAPTERS.length ? 'On to the sandbox' : 'Next chapter');
    control.replaceChildren();
    if (n === 0) {
      title.textContent = '';
      body.replaceChildren();
      box.hidden = true;
      if (!keep && was !== 0) api.write();
      return;
    }
    box.hidden = false;
    box.classList.remove('learn-waiting');
    const c = CHAPTERS[n - 1];
    title.textContent = `${n}. ${c.title}`;
    body.innerHTML = c.html;
    const ctx = {
      ...api,
      control,
      judge,
      setView,
      /** The chapter's task, as a line above its verdict. */
      task(text) {
        const p = document.createElement('p');
        p.className = 'learn-task';
        p.textContent = text;
        control.prepend(p);
      },
      timeline(on) {
        el.panel.classList.toggle('learn-timeline', on);
      },
      /** Show the visitor's finished game on the case's fronts. */
      front(on) {
        el.panel.classList.toggle('learn-front', on);
      },
      drag(on) {
        learn.dragging = on;
        learn.still = on;
      },
    };
    hooks = c.enter(ctx) || {};
  }

  prev.addEventListener('click', () => open(Math.max(1, learn.current - 1)));
  next.addEventListener('click', () => open(learn.current === CHAPTERS.length ? 0 : learn.current + 1));
  back.addEventListener('click', () => open(1));
  // The arrow keys on the chapter bar move between chapters (the field's arrows steer).
  box.querySelector('.learn-nav').addEventListener('keydown', (e) => {
    const n = learn.current;
    let to = -1;
    if (e.key === 'ArrowRight' && n > 0) to = n === CHAPTERS.length ? 0 : n + 1;
    else if (e.key === 'ArrowLeft' && n > 1) to = n - 1;
    else if (e.key === 'Home') to = 1;
    else if (e.key === 'End') to = 0;
    else return;
    e.preventDefault();
    e.stopPropagation();
    open(to);
    // The sandbox hides the chapter bar: its way back takes the focus.
    (to === 0 ? back : dots[to - 1]).focus();
  });

  return learn;
}
