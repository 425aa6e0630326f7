// The page's small DOM helpers, shared by every panel (and, for errorText, the workers:
// nothing here touches the document until it is called).

/** The element with this id; a missing one is a bug of index.html, said in a sentence. */
export function $(id) {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html has no #${id}`);
  return el;
}

/** The text of anything thrown: an Error's message (wasm errors are JsErrors), or the value. */
export function errorText(e) {
  return e && e.message ? e.message : String(e);
}

/**
 * Say `text` (a sentence, or several lines) in a box (an error box or a notice), one
 * paragraph per line, replacing what it said; an empty text hides the box. Never
 * innerHTML: messages quote URLs and file contents.
 */
export function showError(box, text) {
  const lines = (Array.isArray(text) ? text : [text]).filter(Boolean);
  box.replaceChildren(
    ...lines.map((t) => {
      const p = document.createElement('p');
      p.textContent = t;
      return p;
    })
  );
  box.hidden = lines.length === 0;
}

/** A failure of the page itself: into the page's error record and box (www/errors.js). */
export function reportError(text) {
  if (typeof window.feintReportError === 'function') window.feintReportError(text);
  else console.error(text);
}

/** Offer `text` as a download named `name` (a JSON file the visitor keeps). */
export function download(text, name) {
  const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}
