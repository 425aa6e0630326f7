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
import { t, num } from '../lib/i18n.js';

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
  const pct = (x) => t('common.percent', { value: Math.round(100 * x) });

  // The scenario's rule base, parsed once: one from Train, or the shipped one.
  const ruleBase = (speeds) => (llpOverride.has(speeds) ? Promise.resolve(llpOverride.get(speeds).rb) : shippedRuleBase(speeds));

  function fillMembers(objectives, selected) {
    const label = ([m, d], k) => (!invades(m) ? t('learn.evolution.member.none', { k }) : t(k === selected ? 'member.table3' : 'learn.evolution.member', { k, m, inverse: num(d, 4) }));
    el.member.replaceChildren(...objectives.map((o, k) => new Option(label(o, k), String(k))));
  }

  // A robust front's members: [share of training starts not invaded, mean m, mean 1/d].
  function fillRobustMembers(objectives, best, starts) {
    const label = ([f1, f2], k) => t(`member.robust${f1 >= 1 ? '.none' : ''}${k === best ? '.best' : ''}`, { k, starts, rate: pct(1 - f1), m: num(f2, 2) });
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
        deps.notify([t('robust.unloadable', { speeds: t(`speeds.${speeds}`), goal: `G${goal}`, input, reason: errorText(e) })]);
        deps.view.set({ front: 'paper' });
      }
      return null;
    }
    if (mine !== request) return null;
    fillRobustMembers(f.objectives, f.best, f.starts);
    const member = state.view.member;
    if (member !== null && member >= f.objectives.length) {
      deps.notify([t('member.outOfRange.robust', { member, count: f.objectives.length })]);
      state.view.member = null;
    }
    const k = state.view.member === null ? f.best : state.view.member;
    const [f1, f2, f3] = f.objectives[k];
    const trained = t('robust.trained', { starts: f.starts, dist: f.startDist, seed: f.startSeed });
    const how = f1 >= 1 ? t('robust.how.none') : t('robust.how', { rate: pct(1 - f1), m: num(f2, 2), inverse: num(f3, 4) });
    return {
      k,
      genes: f.genes[k],
      defender: f.defender,
      label: t(k === f.best ? 'robust.label.best' : 'robust.label', { speeds: t(`speeds.${speeds}`), goal: `G${goal}`, input, k, trained, defender: f.defender, how }),
      note: spec === f.defender ? '' : t('robust.note', { defender: f.defender }),
      held: { member: k, best: f.best },
      chart: {
        kind: 'robust',
        objectives: f.objectives,
        selected: k,
        caption: t('robust.caption', { input, trained }),
      },
    };
  }

  // Which LLPs drive the cars: the shipped ones, or one from Train (trained or imported).
  function llpNote(speeds, fromFront) {
    const o = llpOverride.get(speeds);
    if (!o) return '';
    return t(fromFront ? 'llp.note.front' : 'llp.note', { label: o.label });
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
      el.member.replaceChildren(new Option(custom.label || t('events.fromEvolve'), 'custom'));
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
          deps.notify([t('member.outOfRange', { member, count: objectives.length })]);
          state.view.member = null;
        }
        const k = state.view.member === null ? selected : state.view.member;
        el.member.value = String(k);
        genes = all.genes(input, k);
        const [m, d] = objectives[k];
        label = t(k === selected ? 'watch.label.table3' : 'watch.label', { speeds: t(`speeds.${speeds}`), goal: `G${goal}`, input, k, defender: against.spec, result: !invades(m) ? t('watch.noInvasion') : t('watch.result', { m, inverse: num(d, 4) }) });
        note = against.note;
        data.member = String(k);
        data.evolvedAgainst = against.spec;
        data.front = 'paper';
        chart = {
          kind: 'paper',
          objectives,
          selected: k,
          caption: t('watch.caption', { input, defender: against.spec }),
        };
        // The robust front's best member beside it, when the case is known to have one.
        const known = deps.heldOut.knownRobustFront(speeds, goal, input);
        const robustBest = known ? known.then((f) => ({ member: f.best, best: f.best })).catch(() => 'missing') : null;
        held = { paper: { member: k, table3: selected, slug: against.slug }, robust: robustBest, watching: 'paper' };
      }
    } else {
      el.member.replaceChildren(new Option('—', ''));
      label = t('watch.label.none', { speeds: t(`speeds.${speeds}`), goal: `G${goal}` });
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
    el.info.textContent = [t('watch.info', { label, defender: r.defender, steps: r.steps, m: r.goalChanges, d: num(r.terminalDistance, 3) }), deps.start.label(poses), note, llpNote(speeds, input > 0 && !custom)].filter(Boolean).join(' ');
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
    el.info.textContent = [t('play.info', { goal: `G${goal}`, defender: spec }), deps.start.label(poses), llpNote(speeds, false)].filter(Boolean).join(' ');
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
    el.info.textContent = t('watch.baseline', { speeds: t(`speeds.${speeds}`), goal: `G${goal}` });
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
      return t('policy.trained', { epochs: info.epochs, seed: info.seed, wi: num(info.wi), wd: num(info.wd) });
    }
    return t('policy.baseline');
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
      el.policyNote.textContent = rb && !rbInfo ? t('policy.trained.short') : policyNote(rbInfo);
      deps.started();
      mark('game-ready');
      if (failure !== null) deps.showError(t('policy.error', { speeds: t(`speeds.${speeds}`), reason: failure }));
    } catch (e) {
      if (mine === request) {
        deps.showError(t('play.error', { reason: errorText(e) }));
        el.outcome.textContent = t('status.notRunning');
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
