// The embed itself, for www/embed.js (the module a host imports, which also defines the
// element): the view keys an embed takes, the URL it opens, and `mount()`, which makes the
// sandboxed iframe and speaks the host's side of the message protocol (docs/EMBED.md).
// Values only ever travel in the iframe's URL hash or in messages, never into markup.

import { VIEW_KEYS } from '../lib/view-keys.js';
import { makePoster } from './poster.js';

/** The view-state keys an embed may set: the core's list, every key a link accepts. */
export const KEYS = VIEW_KEYS;
/** The message protocol's version, the `feint` field of every message. */
export const PROTOCOL = 1;

/** The schemes a `base` may have. */
const SAFE_SCHEMES = ['http:', 'https:'];
/** Longer values are refused here rather than sent: no view value is near this long. */
const MAX_VALUE = 1000;
/** Larger messages from the page are ignored (a game's replay text is far smaller). */
const MAX_MESSAGE = 1 << 20;
/** The messages the playground sends. */
const FROM_PAGE = ['ready', 'view', 'outcome', 'resize', 'error'];
/** The options that are not view state, with the attribute that sets each. */
const OPTIONS = ['base', 'width', 'height', 'title', 'loading', 'clickToRun'];
/** How often, and how many times, the handshake is offered until the page answers. */
const HELLO_MS = 500;
const HELLO_TRIES = 240;
/** An iframe's height follows the page's, within these bounds (CSS pixels). */
const MIN_HEIGHT = 100;
const MAX_HEIGHT = 20000;
const DEFAULT_HEIGHT = '900px';
export const TITLE = 'feint: deception in a pursuit game';
/** Relative bases resolve against the entry module, www/embed.js, beside the page's www/. */
const ENTRY = new URL('../embed.js', import.meta.url);

/** Every embed's iframe window: a message from a sibling embed is not counted as foreign. */
const frames = new WeakSet();

/**
 * `base` resolved against this module's URL, or an Error saying why it is refused: only
 * http:, https: and relative URLs are allowed.
 */
export function checkBase(base) {
  let url;
  try {
    url = new URL(String(base), ENTRY);
  } catch {
    return new Error(`feint embed: base ${quote(base)} is not a URL`);
  }
  if (!SAFE_SCHEMES.includes(url.protocol)) {
    return new Error(`feint embed: base ${quote(base)} was refused: it is a ${url.protocol} URL, and only http:, https: and relative URLs are allowed`);
  }
  return url;
}

/** A value in a message: its first 60 characters, as a JSON string. */
export function quote(v) {
  let s;
  try {
    s = String(v);
  } catch {
    s = '(a value that cannot be read)';
  }
  return JSON.stringify(s.length > 60 ? `${s.slice(0, 60)}…` : s);
}

/**
 * The text of view value `v` for the URL hash: arrays (for `hide` and `show`) joined with
 * commas, anything else as a string; throws a sentence for a value too long or unreadable.
 */
function valueText(key, v) {
  let s;
  try {
    s = Array.isArray(v) ? v.map(String).join(',') : String(v);
  } catch {
    throw new Error(`feint embed: the value of ${key} cannot be read as text`);
  }
  if (s.length > MAX_VALUE) throw new Error(`feint embed: ${key} is ${s.length} characters long, and a view value has at most ${MAX_VALUE}`);
  return s;
}

/**
 * The view keys of `options` as hash text (throws a sentence for an unknown option or a
 * bad value). By default only the playground panel is shown: `hide` is `page`.
 */
function viewOf(options) {
  const view = {};
  for (const [k, v] of Object.entries(options)) {
    if (OPTIONS.includes(k)) continue;
    if (!KEYS.includes(k)) throw new Error(`feint embed: unknown option ${quote(k)} (the view keys are ${KEYS.join(', ')})`);
    if (v !== undefined && v !== null) view[k] = valueText(k, v);
  }
  if (view.hide === undefined) view.hide = 'page';
  return view;
}

/** The URL of the playground page an embed shows, with its view state; throws for a `base` that {@link checkBase} refuses. */
export function embedUrl(options = {}) {
  const base = checkBase(options.base ?? '../index.html');
  if (base instanceof Error) throw base;
  base.hash = hashOf(viewOf(options));
  return base.href;
}

function hashOf(view) {
  const params = new URLSearchParams();
  params.set('v', '1');
  for (const k of KEYS) if (view[k] !== undefined && view[k] !== '') params.set(k, view[k]);
  return params.toString();
}

/** Whether `data` is a message of the protocol, of a known type, and not too large. */
function isMessage(data) {
  if (!data || typeof data !== 'object' || Array.isArray(data)) return false;
  if (data.feint !== PROTOCOL || !FROM_PAGE.includes(data.type)) return false;
  try {
    return JSON.stringify(data).length <= MAX_MESSAGE;
  } catch {
    return false;
  }
}

/**
 * The handle of an embed refused for `error`: no iframe; the element and the console say
 * why, and every method does nothing.
 */
export function refused(element, error) {
  console.error(error.message);
  const p = document.createElement('p');
  p.className = 'feint-embed-error';
  p.setAttribute('role', 'alert');
  p.textContent = `${error.message}.`;
  element.replaceChildren(p);
  const no = () => false;
  return { element, iframe: null, error, ready: false, ignored: 0, play: no, pause: no, restart: no, setView: no, size: no, destroy: () => p.remove() };
}

/**
 * Mount the playground into `element` (its children are replaced). Returns the embed's
 * handle: `element`, `iframe` (null until there is one), `error` (the refusal, if any),
 * `ready` (the page has answered), `ignored` (messages refused), `play()`, `pause()`,
 * `restart()`, `setView(view)` and `destroy()`. Events go to `element`. A refused option
 * gives no iframe: the element shows why (as does the console), and `error` holds it.
 *
 * Options besides the view keys: `base`, `width`, `height` (a CSS length; without it the
 * iframe follows the page's height), `title`, `loading` ('lazy', the default, or 'eager')
 * and `clickToRun` (a poster and a Play button; nothing of the playground is fetched
 * until it is pressed).
 */
export function mount(element, options = {}) {
  if (!(element instanceof Element)) throw new TypeError('feint mount: element must be a DOM element');
  const handle = {
    element,
    iframe: null,
    error: null,
    ready: false,
    ignored: 0,
    play: () => command({ type: 'play' }, true),
    pause: () => command({ type: 'pause' }),
    restart: () => command({ type: 'restart' }),
    setView,
    size,
    destroy,
  };
  let view;
  let base;
  try {
    if (!options || typeof options !== 'object') throw new Error('feint embed: options must be an object');
    base = checkBase(options.base ?? '../index.html');
    if (base instanceof Error) throw base;
    view = viewOf(options);
  } catch (error) {
    return refused(element, error);
  }
  const origin = base.origin;
  // A height the host set; without one the iframe follows the page's `resize`.
  let fixedHeight = options.height === undefined || options.height === null ? null : String(options.height);
  let width = options.width === undefined || options.width === null ? '100%' : String(options.width);
  const queue = [];
  let hello = null;
  let poster = null;

  function emit(type, detail) {
    element.dispatchEvent(new CustomEvent(`feint-${type}`, { detail, bubbles: true }));
  }

  function post(msg) {
    const w = handle.iframe && handle.iframe.contentWindow;
    if (w) w.postMessage({ feint: PROTOCOL, ...msg }, origin);
  }

  /** Send `msg` once the page has answered; `starts` runs a click-to-run embed first. */
  function command(msg, starts = false) {
    if (!handle.iframe) {
      if (!starts || !poster) return false;
      run();
    }
    if (handle.ready) post(msg);
    else queue.push(msg);
    return true;
  }

  /**
   * Change the view in place: `changes` maps view keys to values (null returns a key to
   * its default). Before the iframe exists the change goes into its URL; after, into a
   * `set-view` message, which the page checks with the core's parser (a refusal comes
   * back as `feint-error`). A key or value refused here gives `feint-error` and sends
   * nothing; returns whether the change was taken.
   */
  function setView(changes) {
    let msg;
    try {
      if (!changes || typeof changes !== 'object' || Array.isArray(changes)) throw new Error('feint embed: setView takes an object of view keys');
      msg = {};
      for (const [k, v] of Object.entries(changes)) {
        if (!KEYS.includes(k)) throw new Error(`feint embed: unknown view key ${quote(k)} (the view keys are ${KEYS.join(', ')})`);
        msg[k] = v === null || v === undefined ? null : valueText(k, v);
      }
    } catch (error) {
      emit('error', { feint: PROTOCOL, type: 'error', message: `${error.message}.` });
      return false;
    }
    for (const [k, v] of Object.entries(msg)) {
      if (v === null) delete view[k];
      else view[k] = v;
    }
    if (!handle.iframe) {
      if (poster) poster.describe();
      return true;
    }
    return command({ type: 'set-view', view: msg });
  }

  function onMessage(e) {
    const frame = handle.iframe;
    if (!frame || e.source !== frame.contentWindow) {
      // A sibling embed's page talks to its own element; anything else is foreign.
      if (!(e.source && frames.has(e.source))) handle.ignored++;
      return;
    }
    if (e.origin !== origin || !isMessage(e.data)) {
      handle.ignored++;
      return;
    }
    const msg = e.data;
    if (msg.type === 'ready') {
      handle.ready = true;
      clearInterval(hello);
      hello = null;
      for (const m of queue.splice(0)) post(m);
      emit('ready', msg);
      if (Array.isArray(msg.notices) && msg.notices.length) emit('error', { feint: PROTOCOL, type: 'error', message: msg.notices.map(String).join(' ') });
    } else if (msg.type === 'resize') {
      const h = Number(msg.height);
      if (fixedHeight === null && Number.isFinite(h)) frame.style.height = `${Math.round(Math.min(Math.max(h, MIN_HEIGHT), MAX_HEIGHT))}px`;
    } else emit(msg.type, msg);
  }

  // The handshake: the page learns this page's origin from it and answers `ready`.
  function onLoad() {
    handle.ready = false;
    clearInterval(hello);
    let tries = 0;
    const offer = () => {
      if (handle.ready || ++tries > HELLO_TRIES) {
        clearInterval(hello);
        hello = null;
        return;
      }
      post({ type: 'hello' });
    };
    offer();
    hello = setInterval(offer, HELLO_MS);
  }

  function makeFrame(eager) {
    const iframe = document.createElement('iframe');
    base.hash = hashOf(view);
    iframe.src = base.href;
    iframe.title = options.title === undefined ? TITLE : String(options.title);
    iframe.loading = eager || options.loading === 'eager' ? 'eager' : 'lazy';
    iframe.setAttribute('sandbox', 'allow-scripts allow-same-origin');
    iframe.referrerPolicy = 'no-referrer';
    iframe.style.border = '0';
    iframe.style.display = 'block';
    iframe.style.width = width;
    iframe.style.maxWidth = '100%';
    iframe.style.height = fixedHeight ?? DEFAULT_HEIGHT;
    iframe.addEventListener('load', onLoad);
    handle.iframe = iframe;
    element.replaceChildren(iframe);
    if (iframe.contentWindow) frames.add(iframe.contentWindow);
    iframe.addEventListener('load', () => frames.add(iframe.contentWindow));
  }

  function run() {
    poster = null;
    makeFrame(true);
    handle.iframe.focus();
  }

  /** A new `width` and `height` (CSS lengths; null: the full width, the page's height). */
  function size(w, h) {
    width = w === null || w === undefined ? '100%' : String(w);
    fixedHeight = h === null || h === undefined ? null : String(h);
    if (handle.iframe) {
      handle.iframe.style.width = width;
      if (fixedHeight !== null) handle.iframe.style.height = fixedHeight;
    }
  }

  function destroy() {
    window.removeEventListener('message', onMessage);
    clearInterval(hello);
    if (handle.iframe) handle.iframe.remove();
    if (poster) poster.node.remove();
    handle.iframe = null;
    poster = null;
  }

  window.addEventListener('message', onMessage);
  if (options.clickToRun) {
    poster = makePoster(options, view, run, TITLE);
    element.replaceChildren(poster.node);
  } else makeFrame(false);
  return handle;
}
