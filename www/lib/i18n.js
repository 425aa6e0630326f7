// The page's words in the visitor's language. Every string a visitor reads is a message of
// a catalog, www/i18n/<code>.json, keyed by a stable id; English (en.json) is the source
// and the fallback. The shipped languages are listed once, in the core
// (src/viewstate.rs, LANGUAGES, read here through fieldInfo()); `lang=` of the view state
// chooses one, else the browser's languages, else English.
//
// A catalog is one JSON object. Keys starting with "_" are not messages: "_meta" holds the
// language's name and the glossary of the game's terms (CONTRIBUTING.md, "Adding a
// language"). A message is
// - a string with named placeholders, "Caught at t = {time} s.", filled by t(key, params);
// - or, when it depends on a number, an object of plural forms keyed by the categories of
//   Intl.PluralRules ("zero", "one", "two", "few", "many", "other"; "other" required),
//   chosen by the `count` parameter: {"one": "{count} rule", "other": "{count} rules"}.
// Keys ending in ".html" may hold the inline tags <strong>, <em>, <code>, <var>, <sub>,
// <p> and <br> (with a class); they are the only ones applied as HTML. Numbers are
// formatted by Intl.NumberFormat in the page's language (num()).
//
// The pseudo-locale `qps` is made here from English, not shipped: every message wrapped
// in ⟦…⟧, its letters accented and its vowels doubled (about a third longer), its
// placeholders and tags kept. Text on the page that is not wrapped bypassed the catalog.

const BASE = new URL('../i18n/', import.meta.url);
/** The pseudo-locale's code (the core's PSEUDO_LANG). */
export const PSEUDO = 'qps';

const fetched = new Map(); // code -> Promise<catalog>
let english = {};
let messages = {};
let lang = 'en';
let numberLocale = 'en';
const reported = new Set();
const numberFormats = new Map();
let plurals = new Intl.PluralRules('en');

/**
 * The catalog of `code` (www/i18n/<code>.json), fetched once (index.html preloads
 * en.json beside the wasm); rejects with a sentence naming the file.
 */
export function fetchCatalog(code) {
  if (!fetched.has(code)) {
    const p = fetch(new URL(`${code}.json`, BASE)).then(async (r) => {
      if (!r.ok) throw new Error(`could not load www/i18n/${code}.json (HTTP ${r.status})`);
      const cat = await r.json();
      if (!cat || typeof cat !== 'object' || Array.isArray(cat)) throw new Error(`www/i18n/${code}.json is not a JSON object`);
      return cat;
    });
    p.catch(() => fetched.delete(code));
    fetched.set(code, p);
  }
  return fetched.get(code);
}

/**
 * The language to speak: the link's `lang=` (already checked by the core), else the
 * first of the browser's languages that `shipped` holds (by its primary subtag), else
 * English, the first shipped.
 */
export function chooseLanguage(linked, shipped) {
  if (linked) return linked;
  const prefs = navigator.languages && navigator.languages.length ? navigator.languages : [navigator.language || ''];
  for (const tag of prefs) {
    const base = String(tag).toLowerCase().split('-')[0];
    if (shipped.includes(base)) return base;
  }
  return shipped[0];
}

/**
 * Speak `code` from now on: fetch its catalog (English always, as the fallback), set
 * `<html lang>`. A catalog that cannot be loaded leaves English and rejects with why.
 */
export async function useLanguage(code) {
  english = await fetchCatalog('en');
  if (code === 'en') messages = english;
  else if (code === PSEUDO) messages = pseudoCatalog(english);
  else messages = await fetchCatalog(code);
  lang = code;
  numberLocale = code === PSEUDO ? 'en' : code;
  numberFormats.clear();
  plurals = new Intl.PluralRules(numberLocale);
  document.documentElement.lang = code;
}

/** The language spoken now. */
export function language() {
  return lang;
}

/** Whether the message `key` exists (in English, the source). */
export function has(key) {
  return Object.prototype.hasOwnProperty.call(english, key);
}

/**
 * The message `key` in the page's language with its `{name}` placeholders filled from
 * `params` (numbers formatted by num(), other values as they are); a plural message
 * chooses its form by `params.count`. A key the language lacks falls back to English
 * and is reported once on the console; a key English lacks shows as itself.
 */
export function t(key, params = {}) {
  let m = messages[key];
  if (m === undefined) {
    m = english[key];
    if (!reported.has(key)) {
      reported.add(key);
      if (m === undefined) console.error(`i18n: no message "${key}" in www/i18n/en.json`);
      else console.warn(`i18n: www/i18n/${lang}.json has no message "${key}"; showing English`);
    }
    if (m === undefined) return key;
  }
  if (m && typeof m === 'object') {
    const form = typeof params.count === 'number' ? plurals.select(params.count) : 'other';
    m = m[form] ?? m.other ?? '';
  }
  return String(m).replace(/\{(\w+)\}/g, (all, name) => {
    if (!(name in params)) return all;
    const v = params[name];
    return typeof v === 'number' ? num(v) : String(v);
  });
}

/**
 * `x` in the page's language: `digits` fixed decimals, or without it up to three
 * (Intl.NumberFormat: the language's decimal sign; no grouping, so that seeds, counts and
 * members read as the numbers a link or a file holds).
 */
export function num(x, digits) {
  const key = digits === undefined ? '' : String(digits);
  let f = numberFormats.get(key);
  if (!f) {
    const opts = digits === undefined ? { maximumFractionDigits: 3 } : { minimumFractionDigits: digits, maximumFractionDigits: digits };
    f = new Intl.NumberFormat(numberLocale, { ...opts, useGrouping: false });
    numberFormats.set(key, f);
  }
  return f.format(x);
}

const ATTRS = ['aria-label', 'title', 'placeholder', 'content', 'alt'];

/**
 * Write the catalog into the page under `root`: an element's `data-i18n="key"` sets its
 * text (its markup for a ".html" key), `data-i18n-aria-label`, `data-i18n-title`,
 * `data-i18n-placeholder`, `data-i18n-content` and `data-i18n-alt` set those attributes.
 */
export function applyCatalog(root = document) {
  for (const el of root.querySelectorAll('[data-i18n]')) {
    const key = el.dataset.i18n;
    if (key.endsWith('.html')) el.innerHTML = t(key);
    else el.textContent = t(key);
  }
  for (const attr of ATTRS) {
    for (const el of root.querySelectorAll(`[data-i18n-${attr}]`)) el.setAttribute(attr, t(el.getAttribute(`data-i18n-${attr}`)));
  }
}

/** A language's name in that language ("Deutsch"), for the picker. */
export function languageName(code) {
  if (code === PSEUDO) return t('lang.pseudo');
  try {
    const name = new Intl.DisplayNames([code], { type: 'language' }).of(code);
    return name ? name.charAt(0).toLocaleUpperCase(code) + name.slice(1) : code;
  } catch {
    return code;
  }
}

// ---- The pseudo-locale ------------------------------------------------------------

const ACCENTS = {
  a: 'á', b: 'ƀ', c: 'ç', d: 'ð', e: 'é', f: 'ƒ', g: 'ĝ', h: 'ĥ', i: 'í', j: 'ĵ', k: 'ķ', l: 'ļ', m: 'ɱ',
  n: 'ñ', o: 'ö', p: 'þ', q: 'ǫ', r: 'ŕ', s: 'š', t: 'ţ', u: 'û', v: 'ṽ', w: 'ŵ', x: 'ẋ', y: 'ý', z: 'ž',
  A: 'Á', B: 'Ɓ', C: 'Ç', D: 'Ð', E: 'É', F: 'Ƒ', G: 'Ĝ', H: 'Ĥ', I: 'Í', J: 'Ĵ', K: 'Ķ', L: 'Ļ', M: 'Ṁ',
  N: 'Ñ', O: 'Ö', P: 'Þ', Q: 'Ǫ', R: 'Ŕ', S: 'Š', T: 'Ţ', U: 'Û', V: 'Ṽ', W: 'Ŵ', X: 'Ẋ', Y: 'Ý', Z: 'Ž',
};
const VOWELS = new Set('aeiouyAEIOUY');
// What stays as it is: placeholders, tags, entities, and goal names (G1), which the
// visitor reads on the field too.
const KEEP = /(\{\w+\}|<[^>]*>|&[#\w]+;|\bG\d\b)/;
// Block tags: the text between two of them is wrapped on its own, so that every
// paragraph of a ".html" message reads ⟦…⟧.
const BLOCK = /^<\/?(p|li|ul|ol|div|br)\b/i;

function accent(text) {
  let out = '';
  for (const ch of text) {
    const a = ACCENTS[ch];
    out += a === undefined ? ch : VOWELS.has(ch) ? a + a.toLowerCase() : a;
  }
  return out;
}

/** The pseudo-locale's form of one English message (a string). */
export function pseudo(text) {
  const parts = String(text).split(KEEP);
  const chunks = [[]];
  for (let i = 0; i < parts.length; i++) {
    const p = parts[i];
    if (i % 2 === 1 && BLOCK.test(p)) chunks.push([p], []);
    else chunks[chunks.length - 1].push(i % 2 === 1 ? p : accent(p));
  }
  return chunks
    .map((c) => {
      const s = c.join('');
      if (c.length === 1 && BLOCK.test(s)) return s;
      if (!s.trim()) return s;
      const lead = s.match(/^\s*/)[0];
      const trail = s.match(/\s*$/)[0];
      return `${lead}⟦${s.trim()}⟧${trail}`;
    })
    .join('');
}

function pseudoCatalog(en) {
  const out = {};
  for (const [k, m] of Object.entries(en)) {
    if (k.startsWith('_')) continue;
    if (m && typeof m === 'object') out[k] = Object.fromEntries(Object.entries(m).map(([f, s]) => [f, pseudo(s)]));
    else out[k] = pseudo(m);
  }
  return out;
}
