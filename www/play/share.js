// The watch/play panel's view in the URL hash, and sharing it: "Copy link" and "Copy
// embed code". The core parses and writes the hash (src/viewstate.rs through
// parseViewState / viewStateHash): any string gives a valid view, bad values come back as
// notices. The view itself is `state.view` (www/play/view.js), which the link follows.

import { parseViewState, viewStateHash } from '../pkg/feint.js';
import { errorText } from '../lib/dom.js';
import { PANEL_PARTS } from './view.js';

/**
 * `el` holds the panel's controls, `state.view` the view (www/play/view.js), `view` its
 * table; `notify(lines)` shows notices, `showError(text)` an error.
 */
export function createShare(el, state, view, { notify, showError }) {
  const data = el.panel.dataset;

  /** The view as the link writes it: a member and a front only where they are used. */
  function linkView() {
    const v = state.view;
    const evolved = v.mode === 'watch' && v.input > 0;
    return { ...v, member: evolved ? v.member : null, front: v.learn === 0 && evolved ? v.front : 'paper' };
  }

  /** The link follows the view (a member sent from Evolve has no link of its own). */
  function write() {
    if (state.custom) return;
    try {
      const h = viewStateHash(linkView());
      if (location.hash !== h) history.replaceState(null, '', h);
      data.hash = h;
    } catch (e) {
      showError(`Could not write the link: ${errorText(e)}`);
    }
  }

  /** The link's view into `state.view` and onto the controls; returns its chapter (0: the sandbox). */
  function read() {
    const { state: v, notices } = parseViewState(location.hash);
    view.set({ ...v, member: v.member ?? null, start: v.start ?? null });
    notify(notices);
    data.notices = String(notices.length);
    return v.learn;
  }

  function share(text) {
    el.shareText.hidden = false;
    el.shareText.value = text;
    data.shared = text;
    const done = () => {
      el.shareText.select();
    };
    if (navigator.clipboard && navigator.clipboard.writeText) navigator.clipboard.writeText(text).then(done, done);
    else done();
  }

  el.copyLink.addEventListener('click', () => {
    write();
    share(location.href);
  });
  // The embed's link shows the panel alone (hide=page), lazy-loaded and sandboxed.
  el.copyEmbed.addEventListener('click', () => {
    write();
    const url = new URL(location.href);
    const v = linkView();
    const hide = new Set(['page', ...v.hide]);
    v.hide = [...PANEL_PARTS, 'page'].filter((h) => hide.has(h));
    url.hash = viewStateHash(v);
    share(
      `<iframe src="${url.href}" title="feint: deception in a pursuit game" width="760" height="900" loading="lazy" sandbox="allow-scripts allow-same-origin" referrerpolicy="no-referrer" style="border:0;max-width:100%"></iframe>`
    );
  });

  return { read, write };
}
