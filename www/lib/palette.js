// The one palette of the page's canvases (www/draw.js, www/lib/charts.js,
// www/play/*.js): Okabe–Ito, distinguishable with the common colour-vision deficiencies.
// The legends in index.html (classes in www/style.css) and the colour-count check of the
// e2e test `first_load` (xtask/src/e2e/tests.rs) use the same values; change them together.

export const PALETTE = Object.freeze({
  invader: '#D55E00', // vermillion
  defender: '#0072B2', // blue
  trueGoal: '#009E73', // bluish green
  fakeGoal: '#E69F00', // orange
  belief: '#CC79A7', // reddish purple
  sky: '#56B4E9', // sky blue
  ink: '#222222',
  grid: '#e2e2dc',
  field: '#fbfbf7',
  muted: '#6b6b66',
  old: '#7d7d78', // earlier fronts, fading
});

// The same colours as [r, g, b] for blending (heat maps).
export const RGB = Object.freeze({
  invader: [213, 94, 0],
  defender: [0, 114, 178],
  field: [251, 251, 247],
});

// The goals 1, 2, 3 where a colour names a goal (the HLP's genes): light sky blue,
// yellow and reddish purple.
export const GOAL_COLOURS = Object.freeze(['#9dd2f1', '#f3ea86', '#e3b1cf']);
