// Loading the game the watch/play controls describe: the scenario's rule base (shipped,
// or one from Train through 'feint:llp'), in watch mode the case's three shipped fronts
// and the member to replay (the Table 3 selection unless the visitor or the link chose
// one), and the source that shows it (www/play/source.js): the whole game computed by the
// core (watchGame, what `feint play --json` computes), or a PlayGame the visitor steps.

import { watchGame, parseFront, selectMembers, PlayGame } from '../pkg/feint.js';
import { shippedLlp, shippedFront } from '../lib/assets.js';
import { errorText } from '../lib/dom.js';
import { recordedSource, liveSource } from './source.js';

/**
 * `deps`: the panel's other parts the loader tells about a new game: `overlays`,
 * `front`, `share`, `input`, and `showError`, `notify`, `started()` (the new game is on
 * state.source).
 */
export function createLoader(el, state, deps) {
  const data = el.panel.dataset;
  const llpOverride = new Map(); // speeds -> {json, label} from 'feint:llp'
  let request = 0;

  const llpText = (speeds) => (llpOverride.has(speeds) ? Promise.resolve(llpOverride.get(speeds).json) : shippedLlp(speeds));

  /** The case's three fronts and the Table 3 selection in each. */
  async function fronts(speeds, goal) {
    const texts = await Promise.all([1, 2, 3].map((i) => shippedFront(speeds, goal, i)));
    return { fronts: texts.map((t) => parseFront(t)), selected: selectMembers(texts[0], texts[1], texts[2]) };
  }

  function fillMembers(front, selected) {
    const label = ([m, d], k) => (m >= 1000 ? `#${k}: no invasion` : `#${k}: m = ${m}, 1/d = ${d.toFixed(4)}${k === selected ? ' (Table 3)' : ''}`);
    el.member.replaceChildren(...front.objectives.map((o, k) => new Option(label(o, k), String(k))));
  }

  // Which LLPs drive the cars: the shipped ones, or one from Train (trained or imported).
  function llpNote(speeds, fromFront) {
    const o = llpOverride.get(speeds);
    if (!o) return '';
    return ` Both cars use the ${o.label} rule base${fromFront ? ' (this front was evolved with the shipped one)' : ''}.`;
  }

  /** Watch mode: the member to replay and its whole game. */
  async function watch(mine, llp, speeds, goal, input, casesP) {
    let genes = '';
    let label;
    const custom = state.custom;
    if (custom) {
      goal = custom.goal;
      input = custom.input;
      genes = custom.genes;
      label = custom.label;
      el.member.replaceChildren(new Option(custom.label || 'from Evolve', 'custom'));
    } else if (input > 0) {
      const { fronts: all, selected: sel } = await casesP;
      if (mine !== request) return null;
      const front = all[input - 1];
      const selected = sel[input - 1];
      fillMembers(front, selected);
      if (state.explicitMember !== null && state.explicitMember >= front.genes.length) {
        deps.notify([`Link: member ${state.explicitMember} is out of range (this front has ${front.genes.length}); showing the Table 3 selection.`]);
        state.explicitMember = null;
      }
      const k = state.explicitMember === null ? selected : state.explicitMember;
      el.member.value = String(k);
      genes = front.genes[k];
      const [m, d] = front.objectives[k];
      label = `${speeds}, G${goal}, input set ${input}, member #${k}${k === selected ? ' (Table 3 selection)' : ''}: ${m >= 1000 ? 'evolved without invading' : `m = ${m}, 1/d = ${d.toFixed(4)}`}`;
      data.member = String(k);
    } else {
      el.member.replaceChildren(new Option('—', ''));
      label = `${speeds}, G${goal}: non-deceptive invader`;
      delete data.member;
    }
    const t0 = performance.now();
    const r = watchGame(llp, goal, input, genes);
    data.computeMs = (performance.now() - t0).toFixed(2);
    deps.overlays.setGame({ llp, goal, input, genes, steer: false });
    el.info.textContent = `${label}. ${r.steps} steps, m = ${r.goalChanges} goal changes, terminal distance ${r.terminalDistance.toFixed(3)}.${llpNote(speeds, input > 0 && !custom)}`;
    return { source: recordedSource(state.info, r), goal, input };
  }

  /** The play modes: a live game against the learned defender. */
  function play(mine, llp, speeds, goal, mode) {
    const game = new PlayGame(llp, goal);
    deps.overlays.setGame({ llp, goal, input: 0, genes: '', steer: mode === 'steer' });
    deps.input.pretend = goal;
    const next = mode === 'hlp' ? (g) => g.stepGoal(deps.input.pretend) : (g, src) => g.stepSteer(deps.input.steer(src.row(src.count - 1)));
    el.info.textContent = `You are the invader (vermillion). Your true goal is G${goal}; the defender does not know it.${llpNote(speeds, false)}`;
    data.member = '';
    // The fronts the visitor's game is drawn on at its end.
    fronts(speeds, goal)
      .then((x) => {
        if (mine === request) state.fronts = x.fronts.map((f) => f.objectives);
      })
      .catch(() => {});
    return { source: liveSource(state.info, game, next), goal, input: 0 };
  }

  /** Start the game the controls describe; a newer call supersedes one still loading. */
  async function load() {
    const mine = ++request;
    const mode = el.mode.value;
    const speeds = el.speeds.value;
    const goal = el.goal.value === 'random' ? 1 + (state.seed % 3) : Number(el.goal.value);
    const input = Number(el.input.value);
    try {
      // The LLP file and (watching a shipped front) the case's three fronts load together.
      const casesP = mode === 'watch' && !state.custom && input > 0 ? fronts(speeds, goal) : null;
      if (casesP) casesP.catch(() => {}); // awaited in watch(); a failure is reported there
      const llp = await llpText(speeds);
      if (mine !== request) return;
      const next = mode === 'watch' ? await watch(mine, llp, speeds, goal, input, casesP) : play(mine, llp, speeds, goal, mode);
      if (!next || mine !== request) {
        if (next) next.source.free();
        return;
      }
      if (state.source) state.source.free();
      state.source = next.source;
      state.idx = 0;
      state.trueGoal = next.goal;
      state.games++;
      deps.front.hide();
      const llpFrom = llpOverride.has(speeds) ? 'custom' : 'shipped';
      Object.assign(data, { mode, speeds, goal: String(next.goal), input: String(next.input), games: String(state.games), llp: llpFrom });
      delete data.outcome;
      deps.started();
    } catch (e) {
      if (mine === request) {
        deps.showError(`Could not start the game: ${errorText(e)}`);
        el.outcome.textContent = 'Not running: see the message above.';
      }
    }
  }

  /** A rule base from Train replaces the shipped one of its scenario. */
  function useLlp(speeds, json, label) {
    llpOverride.set(speeds, { json, label });
  }

  return { load, useLlp };
}

/** Fetch what a first view needs while the wasm loads (the shared cache keeps it). */
export function prefetch(speeds, goal, input, watching) {
  shippedLlp(speeds).catch(() => {});
  if (watching && goal >= 1 && input >= 1) for (const i of [1, 2, 3]) shippedFront(speeds, goal, i).catch(() => {});
}
