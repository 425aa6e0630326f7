// Performance marks of the page's start-up, named `feint:<step>`, that
// `cargo xtask bench-web` (xtask/src/bench_web.rs, its first-draw step) reads back with
// performance.getEntriesByType('mark') to say where the time to the first drawn field
// goes. Each step is marked once, the first time it happens:
//   main              www/main.js runs (its module graph is fetched and evaluated)
//   wasm-fetched      the page's wasm has arrived (its resource entry's responseEnd)
//   wasm-instantiated the wasm is compiled and instantiated, fieldInfo() read
//   policies-fetched  the first shipped rule base's text has arrived
//   policies-parsed   the core has parsed it (WebRuleBase)
//   field-drawn       the field is first drawn: on a first visit by www/main.js while the
//                     playground's modules arrive, else by the playground's first frame
//   game-ready        the first game is on the field's source (www/play/load.js)
//   first-frame       the playground's first frame (www/play/frame.js): it is interactive

const done = new Set();
const waiting = new Map(); // step -> [resolve]

/** Mark start-up step `step` now, or at `at` (ms since navigation); only its first time. */
export function mark(step, at) {
  if (done.has(step) || !window.performance || !performance.mark) return;
  done.add(step);
  for (const resolve of waiting.get(step) || []) resolve();
  waiting.delete(step);
  try {
    performance.mark(`feint:${step}`, at === undefined ? undefined : { startTime: at });
  } catch {
    /* an old browser without mark options: the step goes unmarked */
  }
}

/** Resolves once step `step` is marked. */
export function whenMarked(step) {
  if (done.has(step)) return Promise.resolve();
  return new Promise((resolve) => waiting.set(step, [...(waiting.get(step) || []), resolve]));
}

/** When the resource whose URL ends with `suffix` finished arriving, ms since navigation. */
export function arrived(suffix) {
  const e = performance.getEntriesByType('resource').find((r) => r.name.split(/[?#]/)[0].endsWith(suffix));
  return e ? e.responseEnd : undefined;
}
