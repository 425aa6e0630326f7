// The evolve form: reading a run's settings from it (with the core's bounds) and writing
// a run's settings back (a resumed or imported run shows what it is), and the run's LLP:
// the shipped one, or one trained or imported in this page ('feint:llp'). The paper's
// preset and the bounds of every setting come from the core (runRules, src/web/rules.rs),
// which checks a run by the same rules as `feint evolve`.

import { runRules } from '../pkg/feint.js';
import { shippedLlp } from '../lib/assets.js';

/**
 * The core's rules of a run, `{paper: {pop, gens, crossover, mutation}, limits}`, shown on
 * the form: the inputs' bounds and the "Paper budget" button's label. Call once the core
 * is loaded (www/lib/core.js).
 */
export function formRules(el) {
  const rules = runRules();
  const { limits, paper } = rules;
  for (const [input, b] of [
    [el.pop, limits.pop],
    [el.gens, limits.gens],
    [el.crossover, limits.probability],
    [el.mutation, limits.probability],
  ]) {
    input.min = String(b.min);
    input.max = String(b.max);
  }
  el.paper.textContent = `Paper budget (${paper.pop} × ${paper.gens})`;
  return rules;
}

/** The settings of the form, or an Error saying which field is wrong and why. */
export function readForm(el, { limits }) {
  const int = (input, name, { min, max }) => {
    const v = Number(input.value);
    if (!Number.isInteger(v) || v < min || v > max) throw new Error(`${name} must be a whole number from ${min} to ${max}.`);
    return v;
  };
  const prob = (input, name) => {
    const v = Number(input.value);
    const { min, max } = limits.probability;
    if (input.value.trim() === '' || !(v >= min && v <= max)) throw new Error(`${name} must be a probability from ${min} to ${max}.`);
    return v;
  };
  const seed = el.seed.value.trim();
  if (!/^\d{1,20}$/.test(seed)) throw new Error('Seed must be a whole number (0 or more).');
  return {
    speeds: el.speeds.value,
    goal: Number(el.goal.value),
    input: Number(el.input.value),
    pop: int(el.pop, 'Population', limits.pop),
    gens: int(el.gens, 'Generations', limits.gens),
    crossover: prob(el.crossover, 'Crossover probability'),
    mutation: prob(el.mutation, 'Mutation probability'),
    seed,
  };
}

/** Show a run's settings in the form. */
export function fillForm(el, s) {
  el.speeds.value = s.speeds;
  el.goal.value = String(s.goal);
  el.input.value = String(s.input);
  el.pop.value = String(s.pop);
  el.gens.value = String(s.gens);
  el.crossover.value = String(s.crossover);
  el.mutation.value = String(s.mutation);
  el.seed.value = String(s.seed);
}

/** "Paper budget": the paper's population, generations and probabilities. */
export function fillPaper(el, { paper }) {
  el.pop.value = String(paper.pop);
  el.gens.value = String(paper.gens);
  el.crossover.value = String(paper.crossover);
  el.mutation.value = String(paper.mutation);
}

/**
 * The LLP select (#ev-llp): a rule base announced with 'feint:llp' becomes its "trained"
 * option (and is chosen, unless a run is `active()`). Returns `llpFor(speeds)`, the
 * chosen LLP file's text for a run of that scenario, or an Error saying why there is none.
 */
export function createLlpChoice(el, active) {
  const trained = new Map(); // speeds -> {json, label}
  window.addEventListener('feint:llp', (e) => {
    const d = e.detail || {};
    if (typeof d.json !== 'string' || typeof d.speeds !== 'string') return;
    trained.set(d.speeds, { json: d.json, label: d.label || 'trained' });
    let opt = el.llp.querySelector('option[value="trained"]');
    if (!opt) {
      opt = new Option('', 'trained');
      el.llp.append(opt);
    }
    const names = [...trained.entries()].map(([s, t]) => `${s}: ${t.label}`).join('; ');
    opt.textContent = `trained in this page (${names})`;
    if (!active()) {
      el.llp.value = 'trained';
      el.speeds.value = d.speeds;
    }
  });
  return async function llpFor(speeds) {
    if (el.llp.value !== 'trained') return shippedLlp(speeds);
    const t = trained.get(speeds);
    if (!t) throw new Error(`No trained rule base for ${speeds} speeds in this page: train one below, or choose the shipped one.`);
    return t.json;
  };
}
