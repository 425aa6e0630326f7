// The files shipped with the page under www/policies/ (written by `feint train-llp` and
// `feint evolve`), fetched once each and shared by every panel. Their names are here and
// nowhere else. Paths are relative to this module, so the page works under any subpath.

const files = new Map(); // path under www/ -> Promise<string>

/** The URL of a file under www/. */
export function assetUrl(path) {
  return new URL(`../${path}`, import.meta.url);
}

/**
 * The text of a shipped file (path under www/), fetched once; a failed fetch is not kept,
 * so the next call tries again. Rejects with a sentence naming the file.
 */
export function shippedText(path) {
  if (!files.has(path)) {
    const p = fetch(assetUrl(path)).then((r) => {
      if (!r.ok) throw new Error(`could not load www/${path} (HTTP ${r.status})`);
      return r.text();
    });
    p.catch(() => files.delete(path));
    files.set(path, p);
  }
  return files.get(path);
}

/** The shipped `feint-llp` rule base of a speed scenario. */
export const llpPath = (speeds) => `policies/llp-${speeds}.json`;
/**
 * The shipped `feint-front` of one case (goal and input set 1–3), evolved against the
 * paper's defender, or with `against` (a defender's slug) against that one.
 */
export const frontPath = (speeds, goal, input, against = '') =>
  `policies/fronts/${against ? `${against}/` : ''}front-${speeds}-g${goal}-i${input}.json`;
/**
 * The shipped robust `feint-front` of one case: evolved over many starts with the robust
 * objectives (`feint evolve --objectives robust`), against the paper's defender.
 */
export const robustFrontPath = (speeds, goal, input) => `policies/fronts/robust/front-${speeds}-g${goal}-i${input}.json`;
/**
 * The speed scenarios whose nine robust fronts are shipped: the watch panel compares their
 * paper's-start members with the robust ones unasked. For any other the robust front is
 * fetched only when the visitor asks for it (a missing file gets a notice).
 */
export const ROBUST_FRONT_SPEEDS = Object.freeze(['equal', 'superior-invader', 'superior-defender']);
/**
 * The speed scenarios whose fronts are shipped evolved against every other defender too
 * (policies/fronts/<slug>/, one folder per defender of fieldInfo().defenders).
 */
export const DEFENDER_FRONT_SPEEDS = Object.freeze(['equal', 'superior-invader']);

export const shippedLlp = (speeds) => shippedText(llpPath(speeds));
export const shippedFront = (speeds, goal, input, against = '') => shippedText(frontPath(speeds, goal, input, against));
