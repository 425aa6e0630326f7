// feint's embedding API for project sites: `mount(element, options)` and the
// `<feint-playground>` custom element. Both put the playground in a sandboxed iframe whose
// URL hash is the view state the page parses (src/viewstate.rs), and both give the same
// handle: `play()`, `pause()`, `restart()`, `setView(view)`, `destroy()`, and the DOM
// events `feint-ready`, `feint-view`, `feint-outcome` and `feint-error` on the element.
// docs/EMBED.md is the manual: installing, self-hosting, CSP, the sandbox, the messages.
//
//   import { mount } from './node_modules/feint-playground/embed.js';
//   const demo = mount(document.querySelector('#demo'), { mode: 'watch', speeds: 'superior-invader', goal: 2, input: 1 });
//   demo.element.addEventListener('feint-outcome', (e) => console.log(e.detail.outcome));
//
//   <script type="module" src="./node_modules/feint-playground/embed.js"></script>
//   <feint-playground mode="watch" speeds="equal" goal="1" input="0" hide="page,controls"></feint-playground>
//
// The view keys are the core's own list (www/lib/view-keys.js, tested against
// src/viewstate.rs), so an embed accepts exactly what a link accepts; the page inside
// validates every value with the core's parser and shows a notice for a bad one. Nothing
// here puts a value into markup: values only ever travel in the iframe's URL hash or in
// messages, so a hostile attribute cannot run script in the embedding page.
//
// Messages ({feint: 1, type, ...}, the table in docs/EMBED.md) are taken only from this
// embed's own iframe window and only with the origin of its URL, and are sent only to that
// origin, never to '*'. A message that fails a check is ignored and counted
// (`handle.ignored`); nothing here throws on what a window sends.
//
// `base` (the page's URL) is the one option that becomes an address: it must be an http(s)
// URL or a relative one (resolved against this module's URL). Anything else (`javascript:`,
// `data:`, `blob:`, ...) would run in, or replace, the embedding page's context; it is
// refused with a console error and a message in the element, and no iframe is made.

import { KEYS, mount, refused, quote } from './embed/mount.js';

export { KEYS, PROTOCOL, checkBase, embedUrl, mount } from './embed/mount.js';

/** The element's own attributes besides the view keys. */
const ELEMENT_ATTRS = ['base', 'width', 'height', 'loading', 'click-to-run'];
/** HTML's global attributes, which any element may carry (aria-*, data-* and on* too). */
const GLOBAL_ATTRS = new Set('id class style title lang dir hidden tabindex slot part exportparts is role accesskey autofocus autocapitalize contenteditable draggable enterkeyhint inert inputmode nonce popover spellcheck translate itemid itemprop itemref itemscope itemtype writingsuggestions'.split(' '));
const isGlobal = (name) => GLOBAL_ATTRS.has(name) || /^(aria-|data-|on)/.test(name);

/** The attributes that change the view in place; `width` and `height` resize; the others rebuild the embed. */
const VIEW_ATTRS = new Set(KEYS);
const SIZE_ATTRS = new Set(['width', 'height']);

/**
 * `<feint-playground mode="watch" speeds="equal" goal="1" input="1" hide="page,controls">`:
 * every view key as an attribute (a comma list for `hide` and `show`), and `base`,
 * `width`, `height`, `loading`, `click-to-run`. It has the handle's methods and events.
 */
export class FeintPlayground extends HTMLElement {
  static get observedAttributes() {
    return [...KEYS, ...ELEMENT_ATTRS];
  }

  #handle = null;
  /** View attributes changed since the last render: {key: value or null}. */
  #pending = null;
  #rebuild = false;
  #scheduled = false;

  connectedCallback() {
    if (!this.#handle) this.#schedule();
  }

  disconnectedCallback() {
    // A moved element is disconnected and connected again in the same task.
    queueMicrotask(() => {
      if (!this.isConnected && this.#handle) {
        this.#handle.destroy();
        this.#handle = null;
      }
    });
  }

  attributeChangedCallback(name, old, value) {
    if (old === value) return;
    if (this.#handle && !this.#handle.error && VIEW_ATTRS.has(name)) {
      this.#pending = { ...this.#pending, [name]: value };
    } else if (this.#handle && !this.#handle.error && SIZE_ATTRS.has(name)) {
      this.#handle.size(this.getAttribute('width'), this.getAttribute('height'));
      return;
    } else if (this.#handle) this.#rebuild = true;
    this.#schedule();
  }

  /** One render per task, however many attributes changed (an upgrade sets them all). */
  #schedule() {
    if (this.#scheduled) return;
    this.#scheduled = true;
    queueMicrotask(() => {
      this.#scheduled = false;
      if (!this.isConnected) return;
      if (!this.#handle || this.#rebuild) {
        this.#rebuild = false;
        this.#pending = null;
        if (this.#handle) this.#handle.destroy();
        this.#handle = this.#mount();
      } else if (this.#pending) {
        const changes = this.#pending;
        this.#pending = null;
        this.#handle.setView(changes);
      }
    });
  }

  /** The embed the attributes describe; an unknown attribute (most likely a misspelt key) is refused. */
  #mount() {
    const unknown = this.getAttributeNames().find((n) => !KEYS.includes(n) && !ELEMENT_ATTRS.includes(n) && !isGlobal(n));
    if (unknown !== undefined) {
      return refused(this, new Error(`feint embed: unknown attribute ${quote(unknown)} (the view keys are ${KEYS.join(', ')}; also ${ELEMENT_ATTRS.join(', ')})`));
    }
    return mount(this, this.#options());
  }

  #options() {
    const options = {};
    for (const k of KEYS) {
      const v = this.getAttribute(k);
      if (v !== null) options[k] = v;
    }
    for (const [k, attr] of [['base', 'base'], ['width', 'width'], ['height', 'height'], ['loading', 'loading']]) {
      const v = this.getAttribute(attr);
      if (v !== null) options[k] = v;
    }
    if (this.hasAttribute('click-to-run')) options.clickToRun = true;
    return options;
  }

  /** The embed's handle (see mount()), null before the element is connected. */
  get handle() {
    return this.#handle;
  }
  /** Messages refused by this embed (wrong window or origin, malformed, unknown, too large). */
  get ignoredMessages() {
    return this.#handle ? this.#handle.ignored : 0;
  }
  play() {
    return !!this.#handle && this.#handle.play();
  }
  pause() {
    return !!this.#handle && this.#handle.pause();
  }
  restart() {
    return !!this.#handle && this.#handle.restart();
  }
  setView(view) {
    return !!this.#handle && this.#handle.setView(view);
  }
}

if (typeof customElements !== 'undefined' && !customElements.get('feint-playground')) {
  customElements.define('feint-playground', FeintPlayground);
}
