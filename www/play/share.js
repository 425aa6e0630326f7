// The watch/play panel's view in the URL hash, and sharing it: "Copy link" and "Copy
// embed code". The core parses and writes the hash (src/viewstate.rs through
// parseViewState / viewStateHash): any string gives a valid view, bad values come back as
// notices. `front=robust` watches the case's robust front. `hide=` hides parts of the panel (and with `page` the rest of the page);
// `learn=N` is the chapter on screen (state.learn, www/learn/learn.js).

import { parseViewState, viewStateHash } from '../pkg/feint.js';
import { errorText } from '../lib/dom.js';
import { t, language, languageName, PSEUDO } from '../lib/i18n.js';

const OVERLAYS = ['optimal', 'rules'];
const PANEL_PARTS = ['controls', 'legend', 'timeline', 'info'];

/**
 * `el` holds the panel's controls, `state` the panel's state (www/play/state.js);
 * `notify(lines)` shows notices, `showError(text)` an error; `defender` is the panel's
 * defender select (www/play/defender.js).
 */
export function createShare(el, state, { notify, showError, defender }) {
  const data = el.panel.dataset;
  const overlayBox = (name) => document.getElementById(`pl-${name}`);

  /** The view on screen, as the core's ViewState. */
  function view() {
    return {
      mode: el.mode.value,
      speeds: el.speeds.value,
      goal: el.goal.value === 'random' ? 0 : Number(el.goal.value),
      input: Number(el.input.value),
      member: el.mode.value === 'watch' && Number(el.input.value) > 0 ? state.explicitMember : null,
      tier: el.tier.value,
      seed: state.seed,
      defender: defender.value(),
      start: state.start,
      front: state.learn === 0 && el.mode.value === 'watch' && Number(el.input.value) > 0 ? el.frontKind.value : 'paper',
      hide: state.hidden,
      show: OVERLAYS.filter((n) => {
        const b = overlayBox(n);
        return b && b.checked;
      }),
      learn: state.learn,
      lang: state.lang,
    };
  }

  /** The link follows the view (a member sent from Evolve has no link of its own). */
  function write() {
    if (state.custom) return;
    try {
      const h = viewStateHash(view());
      if (location.hash !== h) history.replaceState(null, '', h);
      data.hash = h;
    } catch (e) {
      showError(t('share.error', { reason: errorText(e) }));
    }
  }

  function applyHide(names) {
    state.hidden = names;
    for (const n of PANEL_PARTS) el.panel.classList.toggle(`pl-hide-${n}`, names.includes(n));
    document.body.classList.toggle('pl-hide-page', names.includes('page'));
  }

  /** The link's view onto the controls; returns its chapter (0: the sandbox). */
  function read() {
    const { state: v, notices } = parseViewState(location.hash);
    el.mode.value = v.mode;
    el.speeds.value = v.speeds;
    el.goal.value = v.goal === 0 ? 'random' : String(v.goal);
    el.input.value = String(v.input);
    el.tier.value = v.tier;
    defender.set(v.defender);
    el.frontKind.value = v.front;
    state.start = v.start === undefined ? null : v.start;
    state.seed = v.seed;
    state.explicitMember = v.member === undefined ? null : v.member;
    state.lang = v.lang ?? null;
    applyHide(v.hide);
    for (const n of OVERLAYS) {
      const b = overlayBox(n);
      if (b) b.checked = v.show.includes(n);
    }
    // The core's notices are English sentences; the frame around them is the page's.
    notify(notices.map((text) => t('notice.link', { text })));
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
    const v = view();
    const hide = new Set(['page', ...v.hide]);
    v.hide = [...PANEL_PARTS, 'page'].filter((h) => hide.has(h));
    url.hash = viewStateHash(v);
    share(
      `<iframe src="${url.href}" title="${t('page.title').replace(/[&"<>]/g, (c) => `&#${c.charCodeAt(0)};`)}" width="760" height="900" loading="lazy" sandbox="allow-scripts allow-same-origin" referrerpolicy="no-referrer" style="border:0;max-width:100%"></iframe>`
    );
  });

  /**
   * The language picker (#lang-picker): the shipped languages, each in its own words (and
   * the pseudo-locale while it is spoken). Choosing one keeps it in the link and reloads
   * the page in it.
   */
  function languagePicker(select, info) {
    const codes = info.languages.includes(language()) ? info.languages : [...info.languages, PSEUDO];
    select.replaceChildren(
      ...codes.map((code) => {
        const o = new Option(languageName(code), code);
        o.lang = code;
        return o;
      })
    );
    select.value = language();
    select.addEventListener('change', () => {
      state.lang = select.value;
      try {
        history.replaceState(null, '', viewStateHash(view()));
      } catch (e) {
        showError(t('share.error', { reason: errorText(e) }));
        return;
      }
      location.reload();
    });
  }

  return { read, write, languagePicker };
}
