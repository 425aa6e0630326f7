// A case's three shipped fronts (one per input set), parsed once by the core into a
// WebFronts handle (src/web/files.rs) with their Table 3 selection: the watch panel's
// loader (www/play/load.js) and the chapters (www/learn/) share the one parse.

import { WebFronts } from '../pkg/feint.js';
import { shippedFront } from './assets.js';

const casesLoaded = new Map(); // "against/speeds-goal" -> Promise<WebFronts>

/**
 * A case's three shipped fronts, evolved against the defender of folder `against` ('' the
 * paper's), parsed once (with their Table 3 selection).
 */
export function caseFronts(speeds, goal, against = '') {
  const key = `${against}/${speeds}-${goal}`;
  if (!casesLoaded.has(key)) {
    const p = Promise.all([1, 2, 3].map((i) => shippedFront(speeds, goal, i, against))).then((t) => new WebFronts(t[0], t[1], t[2]));
    p.catch(() => casesLoaded.delete(key));
    casesLoaded.set(key, p);
  }
  return casesLoaded.get(key);
}
