// The Train panel's charts (www/lab/train.js wires them): the moving outcome rates,
// the capture error against the optimal capture point (paper Fig. 4), and the actor's
// steering surface as a heat map over two of the LLP's inputs with its colour bar.

import { drawLines, drawHeatmap, drawColorBar } from '../lib/charts.js';
import { PALETTE } from '../lib/palette.js';

// The LLP inputs, in the order of src/web/train.rs (INPUT_RANGES) and eq. 11: distances
// up to the field's diagonal, angles in [-π, π]; `value` is where a slider starts.
export function llpInputs(info) {
  const diagonal = info.size * Math.SQRT2;
  return [
    { name: 'd_ID, distance to the opponent', short: 'd_ID', min: 0, max: diagonal, value: 15 },
    { name: 'd_G, distance to the goal', short: 'd_G', min: 0, max: diagonal, value: 20 },
    { name: 'α, angle to the opponent', short: 'α', min: -Math.PI, max: Math.PI, value: 0 },
    { name: 'β, angle to the goal', short: 'β', min: -Math.PI, max: Math.PI, value: 0 },
  ];
}
/** Cells per side of the steering surface. */
/** Cells per side of the steering surface. */
export const CELLS = 64;

// π/4 as the axis says it: a simple fraction of π, else radians.
function angleText(a) {
  const k = Math.PI / a;
  return Number.isInteger(Math.round(k * 1e9) / 1e9) ? `π/${Math.round(k)}` : `${a.toFixed(3)} rad`;
}

/**
 * Draw the three charts into `el` (curve, errorChart, heat, bar) for `run` (null before a
 * first run) and `surface` (the worker's last steering surface, or null); `inputs` are
 * llpInputs(info), `maxSteer` the steering limit that scales the heat map.
 */
export function drawTrainCharts(el, { run, surface, inputs, maxSteer }) {
  const epochs = run ? run.epochs : 100;
  const rates = run ? run.rates : [];
  drawLines(
    el.curve,
    [
      { label: 'capture', color: PALETTE.defender, points: rates.map((r) => [r[0], r[1]]) },
      { label: 'invasion', color: PALETTE.invader, points: rates.map((r) => [r[0], r[2]]), dash: [6, 3] },
      { label: 'timeout', color: PALETTE.muted, points: rates.map((r) => [r[0], r[3]]), dash: [2, 3] },
    ],
    [0, epochs],
    [0, 1],
    { xLabel: 'epoch', yLabel: run && run.window ? `rate (last ${run.window})` : 'rate', emptyText: 'Outcome rates of the training games.' }
  );
  const tests = run ? run.tests.filter((t) => t.worst != null) : [];
  const ymax = Math.max(1, ...tests.map((t) => t.worst)) * 1.1;
  drawLines(el.errorChart, [{ color: PALETTE.trueGoal, points: tests.map((t) => [t.epoch, t.worst]), dots: true }], [0, epochs], [0, ymax], {
    xLabel: 'epoch',
    yLabel: 'capture error',
    emptyText: run && run.tests.length ? 'No capture of every goal yet.' : 'Worst distance to the optimal capture point.',
  });
  const x = Number(el.x.value);
  const y = Number(el.y.value);
  drawHeatmap(el.heat, surface && surface.x === x && surface.y === y ? surface.values : null, CELLS, CELLS, [inputs[x].min, inputs[x].max], [inputs[y].min, inputs[y].max], maxSteer, {
    xLabel: inputs[x].name,
    yLabel: inputs[y].short,
    emptyText: x === y ? 'Choose two different inputs.' : 'Train to see the steering surface.',
  });
  drawColorBar(el.bar, maxSteer, `steer −${angleText(maxSteer)} (right)`, `steer +${angleText(maxSteer)} (left)`);
}
