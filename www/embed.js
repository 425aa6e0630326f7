// feint's embedding API for project sites: `mount(element, options)` and the
// `<feint-playground>` custom element. Both put the playground in a lazy-loaded,
// sandboxed iframe whose URL hash is the view state the page parses (src/viewstate.rs,
// `#v=1&mode=…&speeds=…&goal=…&input=…&member=…&tier=…&seed=…&hide=…&show=…`); the page
// validates every value and shows a notice for bad ones, so nothing here trusts its input.
//
//   import { mount } from 'https://example.org/feint/www/embed.js';
//   mount(document.querySelector('#demo'), { mode: 'watch', speeds: 'superior-invader', goal: 2, input: 1 });
//
//   <script type="module" src="https://example.org/feint/www/embed.js"></script>
//   <feint-playground mode="watch" speeds="equal" goal="1" input="0"></feint-playground>
//
// `base` (the page's URL) is the one option that is not view state: it becomes the
// iframe's address, so it must be an http(s) URL or a relative one (resolved against this
// module's URL). Anything else (`javascript:`, `data:`, `blob:`, …) would run in, or
// replace, the embedding page's context; it is refused with a console error and a
// message in the element, and no iframe is made.
//
// What the sandbox isolates: `sandbox="allow-scripts allow-same-origin"` blocks popups,
// forms, top-level navigation, pointer lock and modal dialogs in the playground. When the
// playground is served from another origin than the embedding page, the browser's
// same-origin policy also keeps it out of the embedding page's DOM, storage and cookies.
// When it is served from the embedding page's own origin, it is not isolated: a
// same-origin frame with scripts may reach `parent.document` and could even remove its own
// sandbox, so serve it from its own origin (a subdomain is enough) if the embedding page
// holds anything the playground's code should not reach.

/** The view-state keys an embed may set (the page's URL hash keys). */
export const KEYS = ['learn', 'mode', 'speeds', 'goal', 'input', 'member', 'tier', 'seed'];

/** The schemes a `base` may have. */
const SAFE_SCHEMES = ['http:', 'https:'];

/**
 * `base` resolved against this module's URL, or an Error saying why it is refused: only
 * http:, https: and relative URLs are allowed.
 */
export function checkBase(base) {
  let url;
  try {
    url = new URL(String(base), import.meta.url);
  } catch {
    return new Error(`feint embed: base ${JSON.stringify(String(base))} is not a URL`);
  }
  if (!SAFE_SCHEMES.includes(url.protocol)) {
    return new Error(
      `feint embed: base ${JSON.stringify(String(base))} was refused: it is a ${url.protocol} URL, and only http:, https: and relative URLs are allowed`,
    );
  }
  return url;
}

/** The URL of the playground page an embed shows, with its view state; throws for a `base` that {@link checkBase} refuses. */
export function embedUrl(options = {}) {
  const base = checkBase(options.base ?? '../index.html');
  if (base instanceof Error) throw base;
  const params = new URLSearchParams();
  params.set('v', '1');
  for (const k of KEYS) {
    if (options[k] !== undefined && options[k] !== null) params.set(k, String(options[k]));
  }
  // By default only the playground panel is shown (the rest of the page is hidden).
  const hide = options.hide ?? ['page'];
  if (hide.length) params.set('hide', Array.from(hide, String).join(','));
  // Overlays: show = ['optimal', 'rules'] (or the attribute show="optimal,rules").
  if (options.show && options.show.length) params.set('show', Array.from(options.show, String).join(','));
  base.hash = params.toString();
  return base.href;
}

/**
 * Mount the playground into `element` (its children are replaced). Returns the iframe and
 * a `destroy()` that removes it. A refused `base` gives no iframe: the element shows why
 * (as does the console), and the result is `{ iframe: null, error, destroy }`.
 */
export function mount(element, options = {}) {
  if (!(element instanceof Element)) throw new TypeError('feint mount: element must be a DOM element');
  let src;
  try {
    src = embedUrl(options);
  } catch (error) {
    console.error(error.message);
    const p = document.createElement('p');
    p.className = 'feint-embed-error';
    p.setAttribute('role', 'alert');
    p.textContent = `${error.message}.`;
    element.replaceChildren(p);
    return { iframe: null, error, destroy: () => p.remove() };
  }
  const iframe = document.createElement('iframe');
  iframe.src = src;
  iframe.title = options.title ?? 'feint: deception in a pursuit game';
  iframe.loading = 'lazy';
  iframe.setAttribute('sandbox', 'allow-scripts allow-same-origin');
  iframe.referrerPolicy = 'no-referrer';
  iframe.style.border = '0';
  iframe.style.width = options.width ?? '100%';
  iframe.style.maxWidth = '100%';
  iframe.style.height = options.height ?? '900px';
  element.replaceChildren(iframe);
  return { iframe, destroy: () => iframe.remove() };
}

/** `<feint-playground mode="watch" speeds="equal" goal="1" input="1" hide="page,controls">` */
export class FeintPlayground extends HTMLElement {
  static get observedAttributes() {
    return [...KEYS, 'hide', 'show', 'width', 'height', 'base'];
  }
  connectedCallback() {
    this.render();
  }
  attributeChangedCallback() {
    if (this.isConnected) this.render();
  }
  render() {
    const options = {};
    for (const k of [...KEYS, 'width', 'height', 'base']) {
      const v = this.getAttribute(k);
      if (v !== null) options[k] = v;
    }
    const hide = this.getAttribute('hide');
    if (hide !== null) options.hide = hide.split(',').map((s) => s.trim()).filter(Boolean);
    const show = this.getAttribute('show');
    if (show !== null) options.show = show.split(',').map((s) => s.trim()).filter(Boolean);
    mount(this, options);
  }
}

if (typeof customElements !== 'undefined' && !customElements.get('feint-playground')) {
  customElements.define('feint-playground', FeintPlayground);
}
