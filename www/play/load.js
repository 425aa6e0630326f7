// Loading the game the view describes (`state.view`, www/play/view.js): the scenario's
// rule base (shipped, or one from Train through 'feint:llp'), the defender
// (www/play/defender.js), in watch mode the case's three shipped fronts evolved against
// that defender and the member to replay (the Table 3 selection unless the visitor or the
// link chose one; with Front "robust", a member of the case's shipped robust front,
// evolved over many starts, by default its best in training: www/play/heldout.js), and
// the source that shows it (www/play/source.js): the whole game computed by the
// core (watchGame, what `feint play --json` computes), or a PlayGame the visitor steps.
// Without the scenario's rule base the greedy baselines drive (PlayGame.baseline), the
// page says why, and watching shows the non-deceptive baseline game.

import { watchGame, watchGameFrom, PlayGame, WebRuleBase } from '../pkg/feint.js';
import { shippedLlp } from '../lib/assets.js';
import { caseFronts } from '../lib/fronts.js';
import { shippedRuleBase, invades } from '../lib/core.js';
import { errorText } from '../lib/dom.js';
import { mark } from '../lib/marks.js';
import { recordedSource, liveSource } from './source.js';

/**
 * `deps`: the panel's other parts the loader tells about a new game: `view` (the view
 * table, www/play/view.js), `start`, `defender`,
 * `overlays`, `front`, `share`, `input`, `heldOut` (www/play/heldout.js), `watchFront`
 * (www/play/watchfront.js), and `showError`, `notify`, `started()` (the new game is on
 * state.source).
 */
export function createLoader(el, state, deps) {
  const data = el.panel.dataset;
  const llpOverride = new Map(); // speeds -> {rb: WebRuleBase, label, json, key} from 'feint:llp'
  let request = 0;
  let overrides = 0;
  const pct = (x) => `${Math.round(100 * x)} %`;

  // The scenario's rule base, parsed once: one from Train, or the shipped one.
  const ruleBase = (speeds) => (llpOverride.has(speeds) ? Promise.resolve(llpOverride.get(speeds).rb) : shippedRuleBase(speeds));

  function fillMembers(objectives, selected) {
    const label = ([m, d], k) => (!invades(m) ? `#${k}: no invasion` : `#${k}: m = ${m}, 1/d = ${d.toFixed(4)}${k === selected ? ' (Table 3)' : ''}`);
    el.member.replaceChildren(...objectives.map((o, k) => new Option(label(o, k), String(k))));
  }

  // A robust front's members: [share of training starts not invaded, mean m, mean 1/d].
  function fillRobustMembers(objectives, best, starts) {
    const label = ([f1, f2], k) => `#${k}: ${f1 >= 1 ? `no invasion in ${starts} starts` : `invades ${pct(1 - f1)}, mean m = ${f2.toFixed(2)}`}${k === best ? ' (best)' : ''}`;
    el.member.replaceChildren(...objectives.map((o, k) => new Option(label(o, k), String(k))));
  }

  // The front a watched evolved invader comes from: the Front select's, in the sandbox.
  const frontKind = () => (state.view.learn > 0 ? 'paper' : state.view.front);

  // The LLPs driving the cars, for the held-out games: {key, text: Promise<string>}.
  function llpFor(speeds) {
    const o = llpOverride.get(speeds);
    return o ? { key: o.key, text: Promise.resolve(o.json) } : { key: 'shipped', text: shippedLlp(speeds) };
  }

  /** The member of the case's robust front to watch; null (and a notice) when it has none. */
  async function robustMember(mine, speeds, goal, input, spec) {
    let f;
    try {
      f = await deps.heldOut.robustFront(speeds, goal, input);
    } catch (e) {
      if (mine === request) {
        deps.notify([`No robust front could be loaded for ${speeds} speeds, G${goal}, input set ${input} (${errorText(e)}); watching the paper's-start front.`]);
        deps.view.set({ front: 'paper' });
      }
      return null;
    }
    if (mine !== request) return null;
    fillRobustMembers(f.objectives, f.best, f.starts);
    const member = state.view.member;
    if (member !== null && member >= f.objectives.length) {
      deps.notify([`Link: member ${member} is out of range (this robust front has ${f.objectives.length}); showing its best in training.`]);
      state.view.member = null;
    }
    const k = state.view.member === null ? f.best : state.view.member;
    const [f1, f2, f3] = f.objectives[k];
    const trained = `${f.starts} ${f.startDist} starts (seed ${f.startSeed})`;
    const how = f1 >= 1 ? 'invades from none of them' : `invades from ${pct(1 - f1)} of them, mean m = ${f2.toFixed(2)}, mean 1/d = ${f3.toFixed(4)}`;
    return {
      k,
      genes: f.genes[k],
      defender: f.defender,
      label: `${speeds}, G${goal}, input set ${input}, member #${k}${k === f.best ? ' (best in training)' : ''} of the robust front, evolved over ${trained} against ${f.defender}: ${how}`,
      note: spec === f.defender ? '' : ` This invader was evolved against ${f.defender}.`,
      held: { member: k, best: f.best },
      chart: {
        kind: 'robust',
        objectives: f.objectives,
        selected: k,
        caption: `Robust front, input set ${input}, evolved over ${trained}. Of its three objectives (all minimised) the chart draws the first two: f1, the share of its training starts not invaded, across; f2, the mean goal changes m of its invading games, up. Not drawn: f3, their mean 1 / terminal distance. Ringed: the member watched; click a point to watch another.`,
      },
    };
  }

  // Which LLPs drive the cars: the shipped ones, or one from Train (trained or imported).
  function llpNote(speeds, fromFront) {
    const o = llpOverride.get(speeds);
    if (!o) return '';
    return ` Both cars use the ${o.label} rule base${fromFront ? ' (this front was evolved with the shipped one)' : ''}.`;
  }

  /** Watch mode: the member to replay and its whole game. */
  async function watch(mine, rb, speeds, goal, input, casesP, spec, against, poses) {
    let genes = '';
    let label;
    let note = '';
    let chart = null; // the watched front's chart (www/play/watchfront.js)
    let held = null; // what #pl-heldout judges (www/play/heldout.js)
    const custom = state.custom;
    if (custom) {
      goal = custom.goal;
      input = custom.input;
      genes = custom.genes;
      label = custom.label;
      el.member.replaceChildren(new Option(custom.label || 'from Evolve', 'custom'));
    } else if (input > 0) {
      const robust = frontKind() === 'robust' ? await robustMember(mine, speeds, goal, input, spec) : null;
      const all = await casesP;
      if (mine !== request) return null;
      const selected = all.selected(input);
      if (robust) {
        ({ genes, label, note } = robust);
        el.member.value = String(robust.k);
        data.member = String(robust.k);
        data.evolvedAgainst = robust.defender;
        data.front = 'robust';
        chart = robust.chart;
        held = { paper: { member: selected, table3: selected, slug: against.slug }, robust: Promise.resolve(robust.held), watching: 'robust' };
      } else {
        const objectives = all.objectives(input);
        fillMembers(objectives, selected);
        const member = state.view.member;
        if (member !== null && member >= objectives.length) {
          deps.notify([`Link: member ${member} is out of range (this front has ${objectives.length}); showing the Table 3 selection.`]);
          state.view.member = null;
        }
        const k = state.view.member === null ? selected : state.view.member;
        el.member.value = String(k);
        genes = all.genes(input, k);
        const [m, d] = objectives[k];
        label = `${speeds}, G${goal}, input set ${input}, member #${k}${k === selected ? ' (Table 3 selection)' : ''} of the front evolved against ${against.spec}: ${!invades(m) ? 'evolved without invading' : `m = ${m}, 1/d = ${d.toFixed(4)}`}`;
        note = against.note;
        data.member = String(k);
        data.evolvedAgainst = against.spec;
        data.front = 'paper';
        chart = {
          kind: 'paper',
          objectives,
          selected: k,
          caption: `Paper's-start front, input set ${input}, evolved against ${against.spec}: goal changes m across, 1 / terminal distance up, both minimised. Ringed: the member watched; click a point to watch another.`,
        };
        // The robust front's best member beside it, when the case is known to have one.
        const known = deps.heldOut.knownRobustFront(speeds, goal, input);
        const robustBest = known ? known.then((f) => ({ member: f.best, best: f.best })).catch(() => 'missing') : null;
        held = { paper: { member: k, table3: selected, slug: against.slug }, robust: robustBest, watching: 'paper' };
      }
    } else {
      el.member.replaceChildren(new Option('—', ''));
      label = `${speeds}, G${goal}: non-deceptive invader`;
      delete data.member;
    }
    if (custom || input === 0) {
      delete data.evolvedAgainst;
      delete data.front;
    }
    if (!custom && input === 0) held = { paper: null, robust: null, watching: 'none' };
    el.frontKind.disabled = !!custom || input === 0;
    const t0 = performance.now();
    const r = poses ? watchGameFrom(rb, goal, input, genes, poses, spec) : watchGame(rb, goal, input, genes, spec);
    data.computeMs = (performance.now() - t0).toFixed(2);
    deps.overlays.setGame({ rb, goal, input, genes, steer: false });
    el.info.textContent = `${label}. Defender: ${r.defender}. ${r.steps} steps, m = ${r.goalChanges} goal changes, terminal distance ${r.terminalDistance.toFixed(3)}. ${deps.start.label(poses)}${note}${llpNote(speeds, input > 0 && !custom)}`;
    if (chart) deps.watchFront.show(chart);
    else deps.watchFront.hide();
    // The held-out line is the sandbox's (the chapters hide it).
    if (held && state.view.learn === 0) deps.heldOut.show({ speeds, goal, input, defender: spec, llp: llpFor(speeds), ...held });
    else deps.heldOut.hide();
    return { source: recordedSource(state.info, r), goal, input };
  }

  /** The play modes: a live game against the learned defender (or the baseline one). */
  function play(mine, rb, speeds, goal, mode, spec, against, poses) {
    const game = !rb ? PlayGame.baseline(speeds, goal) : poses ? PlayGame.fromStart(rb, goal, poses, spec) : new PlayGame(rb, goal, spec);
    deps.overlays.setGame(rb ? { rb, goal, input: 0, genes: '', steer: mode === 'steer' } : null);
    deps.input.pretend = goal;
    const next = mode === 'hlp' ? (g) => g.stepGoal(deps.input.pretend) : (g, src) => g.stepSteer(deps.input.steer(src.row(src.count - 1)));
    el.info.textContent = `You are the invader (vermillion). Your true goal is G${goal}; the defender (${spec}) does not know it. ${deps.start.label(poses)}${llpNote(speeds, false)}`;
    data.member = '';
    delete data.evolvedAgainst;
    delete data.front;
    deps.watchFront.hide();
    deps.heldOut.hide();
    // The fronts the visitor's game is drawn on at its end, fetched once the game is under
    // way (www/play/frame.js asks): a first visit does not wait for them.
    state.fronts = null;
    state.loadFronts = () => {
      state.loadFronts = null;
      caseFronts(speeds, goal, against.slug)
        .then((x) => {
          if (mine !== request) return;
          state.fronts = [1, 2, 3].map((i) => x.objectives(i));
          state.dirty = true;
        })
        .catch(() => {});
    };
    return { source: liveSource(state.info, game, next), goal, input: 0 };
  }

  /** Without a rule base, watching: the non-deceptive greedy baseline, stepped live. */
  function baselineWatch(speeds, goal) {
    const game = PlayGame.baseline(speeds, goal);
    deps.overlays.setGame(null);
    el.member.replaceChildren(new Option('—', ''));
    el.info.textContent = `${speeds}, G${goal}: the greedy baselines, not deceptive.`;
    delete data.member;
    delete data.evolvedAgainst;
    delete data.front;
    deps.watchFront.hide();
    deps.heldOut.hide();
    const source = liveSource(state.info, game, (g) => g.stepGoal(goal));
    source.baselineWatch = true;
    return { source, goal, input: 0 };
  }

  // What drives the cars, for #policy-note: `info` is the rule base's info(), or null
  // while the greedy baselines drive.
  function policyNote(info) {
    if (info) {
      return (
        `Trained policies in use: both cars are driven by FACL-trained LLPs (${info.epochs} epochs, seed ${info.seed}, W_I = ${info.wi}, W_D = ${info.wd}); ` +
        'the defender steers to defend the goal it believes in.'
      );
    }
    return 'Baseline policies in use. Invader: greedy baseline: steers straight at its goal. Defender: greedy baseline: steers straight at the invader. No trained rule base is loaded, so no learned or deceptive play is shown.';
  }

  /** Start the game `state.view` describes; a newer call supersedes one still loading. */
  async function load() {
    const mine = ++request;
    state.loadFronts = null;
    const { mode, speeds, input, defender: spec } = state.view;
    const goal = state.view.goal === 0 ? 1 + (state.view.seed % 3) : state.view.goal;
    const against = deps.defender.frontsFor(speeds);
    try {
      // The rule base and (watching a shipped front) the case's three fronts load together.
      const casesP = mode === 'watch' && !state.custom && input > 0 ? caseFronts(speeds, goal, against.slug) : null;
      if (casesP) casesP.catch(() => {}); // awaited in watch(); a failure is reported there
      let rb = null;
      let failure = null;
      try {
        rb = await ruleBase(speeds);
      } catch (e) {
        failure = errorText(e);
      }
      if (mine !== request) return;
      // Without a rule base the baselines play from the paper's start.
      const poses = rb ? deps.start.poses(rb, goal, spec) : null;
      const next =
        !rb && mode === 'watch'
          ? baselineWatch(speeds, goal)
          : mode === 'watch'
            ? await watch(mine, rb, speeds, goal, input, casesP, spec, against, poses)
            : play(mine, rb, speeds, goal, mode, spec, against, poses);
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
      Object.assign(data, { mode, speeds, defender: spec, goal: String(next.goal), input: String(next.input), games: String(state.games), llp: llpFrom, trained: String(!!rb) });
      delete data.outcome;
      let rbInfo = null;
      try {
        rbInfo = rb ? rb.info() : null;
      } catch {
        /* no info: the note names no numbers */
      }
      el.policyNote.textContent = rb && !rbInfo ? 'Trained policies in use.' : policyNote(rbInfo);
      deps.started();
      mark('game-ready');
      if (failure !== null) deps.showError(`Could not load the trained policies for ${speeds} speeds: ${failure}. The greedy baselines drive instead.`);
    } catch (e) {
      if (mine === request) {
        deps.showError(`Could not start the game: ${errorText(e)}`);
        el.outcome.textContent = 'Not running: see the message above.';
      }
    }
  }

  /** A rule base from Train replaces the shipped one of its scenario (parsed here, once). */
  function useLlp(speeds, json, label) {
    const rb = new WebRuleBase(json);
    if (rb.speeds !== speeds) {
      rb.free();
      throw new Error(`the rule base is for ${rb.speeds} speeds, not ${speeds}`);
    }
    // An older one is not freed: a game still loading may hold it.
    llpOverride.set(speeds, { rb, label, json, key: `custom-${++overrides}` });
  }

  return { load, useLlp };
}
