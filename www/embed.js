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

/** The view-state keys an embed may set (the page's URL hash keys). */
export const KEYS = ['mode', 'speeds', 'goal', 'input', 'member', 'tier', 'seed'];

/** The URL of the playground page an embed shows, with its view state. */
export function embedUrl(options = {}) {
  const base = new URL(options.base ?? '../index.html', import.meta.url);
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
 * a `destroy()` that removes it.
 */
export function mount(element, options = {}) {
  if (!(element instanceof Element)) throw new TypeError('feint mount: element must be a DOM element');
  const iframe = document.createElement('iframe');
  iframe.src = embedUrl(options);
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
