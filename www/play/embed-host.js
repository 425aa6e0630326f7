// The playground's side of the embedding protocol (docs/EMBED.md; the host's side is
// www/embed.js): when the page runs inside another page's <feint-playground> or
// mount(), it answers that page. Loaded by www/main.js only when the page is framed.
//
// Only messages from `window.parent` count, and only from the origin that parent
// announced in its first `hello`; every message goes to that origin alone. A playground
// served from its own origin can name the hosts it accepts in index.html's
// `<meta name="feint-allow-origin" content="https://a.example https://b.example">`
// (empty: any host). A message that fails a check is ignored and counted on
// `document.documentElement.dataset.embedIgnored`; nothing here throws on what a window
// sends. `set-view` goes through the core's view-state parser (parseViewState), the same
// that reads a link, and is refused whole, with an `error` answer, if it notices anything.
//
// Sent: ready {version, view, link, notices} once the first frame is drawn; view {view}
// after every change of the link; outcome {...} once per game that reaches its end;
// resize {height} when the page's height changes; error {message}.

import { parseViewState, viewStateHash } from '../pkg/feint.js';
import { atEnd } from './state.js';

const PROTOCOL = 1;
/** Larger messages are ignored: a `set-view` of every key is far smaller. */
const MAX_MESSAGE = 64 * 1024;
const COMMANDS = ['hello', 'play', 'pause', 'restart', 'set-view'];

/** The hosts index.html accepts, or null for any. */
function allowedOrigins() {
  const meta = document.querySelector('meta[name="feint-allow-origin"]');
  const list = meta ? (meta.getAttribute('content') || '').split(/\s+/).filter(Boolean) : [];
  return list.length ? list : null;
}

function isCommand(data) {
  if (!data || typeof data !== 'object' || Array.isArray(data)) return false;
  if (data.feint !== PROTOCOL || !COMMANDS.includes(data.type)) return false;
  try {
    return JSON.stringify(data).length <= MAX_MESSAGE;
  } catch {
    return false;
  }
}

/**
 * Start listening (before the playground exists, so that the host's first `hello` is not
 * missed); `openedWith` is the link the page was opened with, before the playground
 * rewrote it. Returns `{ attach(info, playground), fail(text) }`: `attach` once the playground
 * runs (`playground` is what startPlayground returns: its state, setPlaying, begin, restart,
 * followLink), `fail` when it cannot start.
 */
export function listen(openedWith) {
  const root = document.documentElement;
  const allowed = allowedOrigins();
  let parentOrigin = null;
  let pg = null;
  let info = null;
  let readySent = false;
  let failed = null;
  let failSent = false;
  let ignored = 0;

  const ignore = () => {
    ignored++;
    root.dataset.embedIgnored = String(ignored);
  };
  const post = (type, fields) => {
    if (parentOrigin) window.parent.postMessage({ feint: PROTOCOL, type, ...fields }, parentOrigin);
  };
  const panel = () => document.getElementById('play-panel');
  const viewNow = () => parseViewState((panel() && panel().dataset.hash) || location.hash).state;

  function sendReady() {
    if (readySent || !parentOrigin) return;
    if (failed) {
      if (!failSent) post('error', { message: failed });
      failSent = true;
      return;
    }
    if (!pg || !panel() || panel().dataset.ready !== 'true') return;
    readySent = true;
    const link = parseViewState(openedWith);
    post('ready', { version: info.version, view: viewNow(), link: link.state, notices: link.notices });
    watch();
  }

  /** The changes the host hears about: the link, a game's end, the page's height. */
  function watch() {
    const p = panel();
    let lastHash = p.dataset.hash;
    let lastGame = null;
    const outcome = () => {
      const g = game();
      if (!g || g.source === lastGame) return;
      lastGame = g.source;
      const d = p.dataset;
      const v = viewNow();
      const fields = {
        mode: v.mode,
        speeds: v.speeds,
        goal: g.goal,
        input: v.input,
        member: d.member === undefined || d.member === '' ? null : Number(d.member),
        defender: d.defender || v.defender,
        start: d.start || 'paper',
        outcome: g.outcome,
        t: g.t,
        m: g.m,
        d: g.d,
      };
      if (g.replay !== undefined) fields.replay = g.replay;
      post('outcome', fields);
    };
    new MutationObserver(() => {
      if (p.dataset.hash !== lastHash) {
        lastHash = p.dataset.hash;
        post('view', { view: viewNow() });
      }
      if (p.dataset.outcome) outcome();
    }).observe(p, { attributes: true, attributeFilter: ['data-hash', 'data-outcome'] });
    if (p.dataset.outcome) outcome();
    let lastHeight = 0;
    const height = () => {
      const h = Math.ceil(root.getBoundingClientRect().height);
      if (h !== lastHeight) {
        lastHeight = h;
        post('resize', { height: h });
      }
    };
    new ResizeObserver(height).observe(document.body);
    height();
  }

  /** Play: a waiting game starts, a watched game at its end plays again. */
  function play() {
    const st = pg.state;
    if (st.waiting) pg.begin();
    else if (!st.playing) {
      if (st.source && !st.source.live && atEnd(st)) st.idx = 0;
      st.pose = null;
      pg.setPlaying(true);
    }
    st.dirty = true;
  }

  /** The game on screen once its end is on screen: {source, outcome, goal, t, m, d}; else null. */
  function game() {
    const st = pg.state;
    const src = st.source;
    if (!src || !src.outcome || !src.summary || !atEnd(st)) return null;
    return { source: src, outcome: src.outcome, goal: st.trueGoal, t: src.at(src.count - 1, 't'), m: src.summary.goalChanges, d: src.summary.terminalDistance };
  }

  /** The host's view keys over the link's; applied only if the core notices nothing. */
  function setView(changes) {
    if (!changes || typeof changes !== 'object' || Array.isArray(changes)) {
      post('error', { message: 'set-view needs a view: an object of view keys.' });
      return;
    }
    const params = new URLSearchParams(((panel() && panel().dataset.hash) || location.hash).replace(/^#/, ''));
    for (const [k, v] of Object.entries(changes)) {
      if (v === null || v === undefined) params.delete(k);
      else params.set(k, Array.isArray(v) ? v.map(String).join(',') : String(v));
    }
    params.set('v', '1');
    const { state, notices } = parseViewState(`#${params}`);
    if (notices.length) {
      post('error', { message: `The view was not changed: ${notices.join(' ')}` });
      return;
    }
    const hash = viewStateHash(state);
    if (hash === location.hash) return;
    history.replaceState(null, '', hash);
    pg.followLink();
  }

  window.addEventListener('message', (e) => {
    if (e.source !== window.parent || !isCommand(e.data)) {
      ignore();
      return;
    }
    const msg = e.data;
    if (msg.type === 'hello') {
      if (parentOrigin === null && (!allowed || allowed.includes(e.origin))) {
        parentOrigin = e.origin;
        sendReady();
      } else if (parentOrigin !== e.origin) ignore();
      return;
    }
    if (e.origin !== parentOrigin || !readySent) {
      ignore();
      return;
    }
    try {
      if (msg.type === 'play') play();
      else if (msg.type === 'pause') {
        pg.setPlaying(false);
        pg.state.dirty = true;
      }
      else if (msg.type === 'restart') pg.restart();
      else setView(msg.view);
    } catch (err) {
      post('error', { message: `The playground could not do ${msg.type}: ${err && err.message ? err.message : String(err)}` });
    }
  });

  return {
    attach(coreInfo, playground) {
      info = coreInfo;
      pg = playground;
      const p = panel();
      if (p.dataset.ready === 'true') sendReady();
      else {
        const o = new MutationObserver(() => {
          if (p.dataset.ready === 'true') {
            o.disconnect();
            sendReady();
          }
        });
        o.observe(p, { attributes: true, attributeFilter: ['data-ready'] });
      }
    },
    fail(text) {
      failed = text;
      sendReady();
    },
  };
}
