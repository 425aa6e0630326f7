// Fills #by-mount in www/embed-demo.html through the embedding API (www/embed.js), and
// lists the embeds' events in #demo-log: what a host page hears (docs/EMBED.md).
import { mount } from './embed.js';

mount(document.getElementById('by-mount'), {
  mode: 'watch',
  speeds: 'superior-invader',
  goal: 2,
  input: 1,
  tier: 'end',
  height: '700px',
});

const log = document.getElementById('demo-log');
const line = (e) => {
  const d = e.detail || {};
  const what = {
    'feint-ready': () => `ready (feint ${d.version})`,
    'feint-view': () => `view: ${d.view && d.view.mode}, ${d.view && d.view.speeds}`,
    'feint-outcome': () => `${d.outcome} at t = ${Number(d.t).toFixed(1)} s, m = ${d.m}, d = ${Number(d.d).toFixed(3)}`,
    'feint-error': () => `error: ${d.message}`,
  }[e.type];
  const li = document.createElement('li');
  li.textContent = `${e.target.id}: ${what()}`;
  log.append(li);
};
for (const t of ['feint-ready', 'feint-view', 'feint-outcome', 'feint-error']) document.addEventListener(t, line);
