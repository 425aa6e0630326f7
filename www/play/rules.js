// The "rules firing" overlay of the watch/play panel: for each fuzzy controller
// at the instant on screen, its whole rule grid as a heat map of consequents with the
// (at most 16) firing rules marked by strength, its inputs, output and strongest rule.
// Pure drawing over the data of the wasm `RuleView` (src/web/play.rs, src/deception/
// explain.rs): no game logic here.

import { PALETTE, RGB, GOAL_COLOURS } from '../lib/palette.js';
import { t, num } from '../lib/i18n.js';

const INPUTS = {
  llp: ['d_ID', 'd_G', 'α', 'β'],
  1: ['X_IG', 'Y_IG', 'X_ID', 'Y_ID'],
  2: ['X_IG', 'Y_IG', 'LOS_ID', 'd_ID'],
  3: ['X_IG', 'Y_IG', 'd_ID', 'θ_D'],
};
// HLP genes 1, 2, 3 (the goal to pretend) in the goals' colours; LLP consequents from
// blue (steer right) through the field's colour to vermillion (steer left).
const GENE_COLOURS = GOAL_COLOURS;
const NEG = RGB.defender;
const POS = RGB.invader;
const MID = RGB.field;

function mix(a, b, t) {
  return `rgb(${a.map((v, i) => Math.round(v + (b[i] - v) * t)).join(',')})`;
}

/**
 * Parse `RuleView.at(row)`'s flat array into controllers:
 * [{inputs: [4], output, rules: [{rule, phi, w}]}] in the order invader LLP, defender LLP, HLP.
 */
export function parseFiring(flat) {
  const out = [];
  let i = 0;
  while (i + 6 <= flat.length) {
    const inputs = Array.from(flat.subarray ? flat.subarray(i, i + 4) : flat.slice(i, i + 4));
    const output = flat[i + 4];
    const n = flat[i + 5];
    i += 6;
    const rules = [];
    for (let j = 0; j < n; j++, i += 3) rules.push({ rule: flat[i], phi: flat[i + 1], w: flat[i + 2] });
    out.push({ inputs, output, rules });
  }
  return out;
}

/**
 * A drawer for one canvas. `draw(panels)` paints one panel per controller:
 * panels = [{title, kind: 'llp' | 'hlp', input (HLP input set), k, table (all consequents),
 *            firing ({inputs, output, rules}), note}]
 */
export function createRulesDrawer(canvas) {
  const ctx = canvas.getContext('2d');
  const cache = new Map(); // table -> offscreen heat map

  function heat(panel, px) {
    const key = panel.table;
    let hit = cache.get(key);
    if (hit && hit.px === px) return hit.img;
    const side = panel.k * panel.k;
    const img = document.createElement('canvas');
    img.width = px;
    img.height = px;
    const g = img.getContext('2d');
    const cell = px / side;
    const maxW = panel.kind === 'llp' ? Math.max(1e-9, ...Array.from(panel.table, Math.abs)) : 1;
    for (let r = 0; r < panel.table.length; r++) {
      const w = panel.table[r];
      g.fillStyle =
        panel.kind === 'llp' ? (w < 0 ? mix(MID, NEG, -w / maxW) : mix(MID, POS, w / maxW)) : GENE_COLOURS[Math.max(0, Math.min(2, w - 1))];
      const row = Math.floor(r / side);
      const col = r % side;
      g.fillRect(Math.floor(col * cell), Math.floor(row * cell), Math.ceil(cell), Math.ceil(cell));
    }
    // Block lines: one block per triangle of the first and of the third input.
    g.strokeStyle = 'rgba(34,34,34,0.35)';
    g.lineWidth = 1;
    for (let b = 1; b < panel.k; b++) {
      const p = Math.round(b * panel.k * cell) + 0.5;
      g.beginPath();
      g.moveTo(p, 0);
      g.lineTo(p, px);
      g.moveTo(0, p);
      g.lineTo(px, p);
      g.stroke();
    }
    if (cache.size >= 6) cache.clear();
    cache.set(key, { px, img });
    return img;
  }

  function draw(panels) {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const cssW = Math.max(r.width, 1);
    const cols = Math.max(1, Math.min(panels.length, Math.floor(cssW / 190)));
    const rowsN = Math.ceil(panels.length / cols);
    const panelW = cssW / cols;
    const mapCss = Math.min(panelW - 28, 260);
    const panelH = mapCss + 104;
    const cssH = rowsN * panelH;
    if (Math.abs(r.height - cssH) > 0.5) canvas.style.height = `${cssH}px`;
    const pw = Math.round(cssW * dpr);
    const ph = Math.round(cssH * dpr);
    if (canvas.width !== pw || canvas.height !== ph) {
      canvas.width = pw;
      canvas.height = ph;
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, cssW, cssH);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, cssW, cssH);
    panels.forEach((p, n) => {
      const x0 = (n % cols) * panelW + (panelW - mapCss - 14) / 2 + 14;
      const y0 = Math.floor(n / cols) * panelH;
      drawPanel(p, x0, y0, mapCss, dpr);
    });
  }

  function drawPanel(p, x0, y0, size, dpr) {
    const names = p.kind === 'llp' ? INPUTS.llp : INPUTS[p.input];
    const f = p.firing;
    ctx.fillStyle = PALETTE.ink;
    ctx.font = '600 12px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    const out = p.kind === 'llp' ? t('rules.steer.rad', { value: num(f.output, 3) }) : t('rules.output', { value: num(f.output, 2), goal: `G${f.output < 5 / 3 ? 1 : f.output < 7 / 3 ? 2 : 3}` });
    ctx.fillText(`${p.title} · ${out}`, x0 - 14, y0 + 4, size + 14);
    const top = y0 + 22;
    ctx.drawImage(heat(p, Math.round(size * dpr)), x0, top, size, size);
    ctx.strokeStyle = PALETTE.ink;
    ctx.lineWidth = 1;
    ctx.strokeRect(x0 - 0.5, top - 0.5, size + 1, size + 1);
    // Axis names: rows are (input 1, input 2), columns (input 3, input 4).
    ctx.fillStyle = PALETTE.muted;
    ctx.font = '10px system-ui, sans-serif';
    ctx.save();
    ctx.translate(x0 - 4, top + size / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    ctx.fillText(`${names[0]} ▸ ${names[1]}`, 0, 0);
    ctx.restore();
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    ctx.fillText(`${names[2]} ▸ ${names[3]}`, x0 + size / 2, top + size + 2);
    // The firing rules: dark squares, opacity by normalised strength, each outlined (the
    // 16 fall in 2 x 2 clusters: neighbouring triangles of every input).
    const side = p.k * p.k;
    const cell = size / side;
    const maxPhi = Math.max(1e-12, ...f.rules.map((q) => q.phi));
    const grow = Math.max(0, (5 - cell) / 2); // tiny HLP cells are drawn a little larger
    for (const q of f.rules) {
      const cx = x0 + (q.rule % side) * cell - grow;
      const cy = top + Math.floor(q.rule / side) * cell - grow;
      const c = cell + 2 * grow;
      ctx.fillStyle = `rgba(34,34,34,${(0.2 + 0.8 * (q.phi / maxPhi)).toFixed(3)})`;
      ctx.fillRect(cx, cy, c, c);
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 1;
      ctx.strokeRect(cx + 0.5, cy + 0.5, c - 1, c - 1);
      ctx.strokeStyle = PALETTE.ink;
      ctx.lineWidth = 1.5;
      ctx.strokeRect(cx - 0.75, cy - 0.75, c + 1.5, c + 1.5);
    }
    // Inputs and the strongest rule in words.
    const best = f.rules.reduce((a, b) => (b.phi > a.phi ? b : a), f.rules[0]);
    ctx.fillStyle = PALETTE.ink;
    ctx.textAlign = 'left';
    ctx.font = '10px system-ui, sans-serif';
    const y = top + size + 16;
    const left = x0 - 14;
    const room = size + 14;
    ctx.fillText(t('rules.now', { inputs: names.map((nm, j) => `${nm} ${num(f.inputs[j], 2)}`).join(' · ') }), left, y, room);
    if (best) {
      const cellIdx = [];
      let rest = best.rule;
      for (let j = 3; j >= 0; j--) {
        cellIdx[j] = rest % p.k;
        rest = Math.floor(rest / p.k);
      }
      const then = p.kind === 'llp' ? t('rules.steer', { value: num(best.w, 3) }) : `G${best.w}`;
      ctx.fillText(t('rules.strongest', { count: f.rules.length, phi: num(best.phi, 2) }), left, y + 13, room);
      ctx.fillText(t('rules.then', { conditions: cellIdx.map((c, j) => t('rules.is', { input: names[j], triangle: `T${c + 1}` })).join(', '), then }), left, y + 26, room);
    }
    if (p.note) {
      ctx.fillStyle = PALETTE.muted;
      ctx.fillText(p.note, left, y + 39, room);
    }
  }

  return { draw };
}
