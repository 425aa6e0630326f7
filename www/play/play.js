// Watch and play modes: the section #play-panel of index.html.
//
// Watch: one whole game is computed by the wasm core (`watchGame`, the function
// `feint play --json` calls) and replayed here; the page only draws and scrubs it.
// Play: a `PlayGame` stepped by the visitor, steering (arrows, A/D, pointer) or being the
// higher-level policy (keys 1/2/3, tapping a goal), against the learned defender.
//
// Contract with the e2e tests (xtask/src/e2e/play_tests.rs), on #play-panel's dataset:
//   ready 'true' once a first frame is drawn; mode; speeds; goal; input; member
//   step / steps (current row, rows in the watched game); games (games started)
//   outcome 'capture' | 'invasion' | 'timeout' once the frame on screen is the end
//   firstFrameMs (since navigation), frameMs (mean rAF interval while playing), drawMs
//   computeMs: the main-thread time of computing the watched game (watchGame)
//   rules: firing-rule counts per controller ('16,16,16') while #pl-rules is checked
//   llp: 'shipped' | 'custom' (a rule base from Train, trained or imported, drives the cars)
//   window.__feintTrajectory() -> the watched game's rows, flat numbers (9 per row)
//   window.__feintRules() -> the rules overlay's data at the instant drawn (RuleView.at)
// Events: listens for 'feint:watch' {speeds, goal, input, genes, label} (www/evolve/) and
// 'feint:llp' {speeds, json, label} (the trained LLP replaces the shipped one).

import { watchGame, parseFront, selectMembers, PlayGame, RuleView, parseViewState, viewStateHash, optimalOverlay } from '../pkg/feint.js';
import { createRenderer } from '../draw.js';
import { PALETTE } from '../lib/palette.js';
import { $, errorText as msg, showError as say } from '../lib/dom.js';
import { shippedLlp, shippedFront } from '../lib/assets.js';
import { loadCore, fillScenarioSelects, initialValue } from '../lib/core.js';
import { createRulesDrawer, parseFiring } from './rules.js';

const STEPS_PER_SECOND = 10; // 1 / dt

const llpOverride = new Map(); // speeds -> {json, label} from feint:llp
const llpText = (speeds) => (llpOverride.has(speeds) ? Promise.resolve(llpOverride.get(speeds).json) : shippedLlp(speeds));
const frontText = shippedFront;

// Settles once the link's view (hide=, …) is applied to the page, or the panel failed to
// start: main.js waits for it before drawing its own field, which a link may hide.
let markViewApplied;
export const viewApplied = new Promise((resolve) => {
  markViewApplied = resolve;
});

const OUTCOME_WORDS = {
  capture: 'Captured',
  invasion: 'Invasion',
  timeout: 'Timeout',
};

function start(info) {
  const ROW = info.ROW.LEN;
  const panel = $('play-panel');
  const data = panel.dataset;
  const el = {
    field: $('pl-field'),
    timeline: $('pl-timeline'),
    outcome: $('pl-outcome'),
    mode: $('pl-mode'),
    speeds: $('pl-speeds'),
    goal: $('pl-goal'),
    input: $('pl-input'),
    member: $('pl-member'),
    play: $('pl-play'),
    step: $('pl-step'),
    tier: $('pl-tier'),
    replay: $('pl-replay'),
    info: $('pl-info'),
    help: $('pl-help'),
    frontFig: $('pl-front-fig'),
    front: $('pl-front'),
    error: $('pl-error'),
    notice: $('pl-notice'),
    copyLink: $('pl-copy-link'),
    copyEmbed: $('pl-copy-embed'),
    shareText: $('pl-share-text'),
    tour: $('pl-tour'),
  };
  const renderer = createRenderer(el.field);
  const goals = info.goals;
  const maxRows = info.maxSteps + 1;

  // The game on screen, in one shape for both modes: rows (flat, ROW per row), count.
  let rows = new Float64Array(ROW * maxRows);
  let count = 0; // rows recorded
  let idx = 0; // row on screen (float while playing)
  let trueGoal = 2;
  let outcome; // the game's outcome once known
  let summary = null; // {goalChanges, terminalDistance, objectives}
  let playing = true;
  let visible = true;
  let dirty = true;
  let live = null; // PlayGame in play modes
  let pretend = 1; // be-the-HLP goal
  const keys = { left: false, right: false };
  let pointerTarget = null; // [x, y] in field units while the pointer steers
  let custom = null; // {genes, label, speeds, goal, input} from feint:watch
  let explicitMember = null; // a member chosen by the visitor or the link; null = Table 3
  let seed = 1; // the random goal's seed (in the link)
  let hidden = [];
  let tour = 0; // guided first visit: 1 non-deceptive, 2 deceptive, 0 off
  let tourTimer = 0;
  let firstFrame = true;
  let request = 0;
  let games = 0;
  let frames = 0;
  let drawMs = 0;
  let rafN = 0;
  let rafSum = 0;
  let lastNow = 0;
  const trail = { invader: new Float64Array(2 * maxRows), defender: new Float64Array(2 * maxRows), count: 0 };

  const showError = (text) => say(el.error, text);
  const clearError = () => say(el.error, '');

  function setRows(flat) {
    count = flat.length / ROW;
    rows = new Float64Array(ROW * maxRows);
    rows.set(flat);
    for (let k = 0; k < count; k++) pushTrail(k);
  }
  function pushTrail(k) {
    trail.invader[2 * k] = rows[k * ROW + 1];
    trail.invader[2 * k + 1] = rows[k * ROW + 2];
    trail.defender[2 * k] = rows[k * ROW + 4];
    trail.defender[2 * k + 1] = rows[k * ROW + 5];
  }
  const cur = () => Math.min(Math.floor(idx), Math.max(count - 1, 0));
  const atEnd = () => outcome && cur() === count - 1;

  function updateHelp() {
    const mode = el.mode.value;
    panel.classList.toggle('pl-playing-mode', mode !== 'watch');
    el.help.textContent =
      mode === 'watch'
        ? 'Watch: the invader (vermillion) pretends to head for the goal at the end of its dashed line; the defender (blue) defends the goal ringed in purple, the one the invader has most recently approached fastest. Drag the timeline to scrub.'
        : mode === 'steer'
          ? 'Steer the invader: ← → or A / D, or hold the pointer (or a finger) on the field to steer toward it. Reach your true goal without being caught. Space pauses.'
          : 'Be the higher-level policy: press 1, 2 or 3 (or tap a goal) to choose the goal you pretend to head for; the learned controller drives there. Space pauses.';
  }

  // --- loading a game ------------------------------------------------------------------

  async function members(speeds, goal, input) {
    const texts = await Promise.all([1, 2, 3].map((i) => frontText(speeds, goal, i)));
    const fronts = texts.map((t) => parseFront(t));
    const sel = selectMembers(texts[0], texts[1], texts[2]);
    return { front: fronts[input - 1], selected: sel[input - 1], fronts };
  }

  function fillMembers(front, selected) {
    const opts = front.objectives.map(([m, d], k) => {
      const o = document.createElement('option');
      o.value = String(k);
      o.textContent =
        m >= 1000 ? `#${k}: no invasion` : `#${k}: m = ${m}, 1/d = ${d.toFixed(4)}${k === selected ? ' (Table 3)' : ''}`;
      return o;
    });
    el.member.replaceChildren(...opts);
  }

  async function newGame({ keepMember = false } = {}) {
    const mine = ++request;
    const mode = el.mode.value;
    const speeds = el.speeds.value;
    const random = el.goal.value === 'random';
    let goal = random ? 1 + (seed % 3) : Number(el.goal.value);
    const input = Number(el.input.value);
    try {
      // The LLP file and (watching a shipped front) the case's three fronts load together.
      const frontsP = mode === 'watch' && !custom && input > 0 ? members(speeds, goal, input) : null;
      if (frontsP) frontsP.catch(() => {}); // awaited below; a failure is reported there
      const llp = await llpText(speeds);
      if (mine !== request) return;
      if (live) {
        live.free();
        live = null;
      }
      outcome = undefined;
      summary = null;
      el.frontFig.hidden = true;
      if (mode === 'watch') {
        let genes = '';
        let label;
        if (custom) {
          goal = custom.goal;
          genes = custom.genes;
          label = custom.label;
          el.member.replaceChildren(new Option(custom.label || 'from Evolve', 'custom'));
        } else if (input > 0) {
          const { front, selected } = await frontsP;
          if (mine !== request) return;
          void keepMember;
          fillMembers(front, selected);
          if (explicitMember !== null && explicitMember >= front.genes.length) {
            notify([`Link: member ${explicitMember} is out of range (this front has ${front.genes.length}); showing the Table 3 selection.`]);
            explicitMember = null;
          }
          el.member.value = String(explicitMember === null ? selected : explicitMember);
          const k = Number(el.member.value);
          genes = front.genes[k];
          const [m, d] = front.objectives[k];
          label = `${speeds}, G${goal}, input set ${input}, member #${k}${k === selected ? ' (Table 3 selection)' : ''}: ${m >= 1000 ? 'evolved without invading' : `m = ${m}, 1/d = ${d.toFixed(4)}`}`;
          data.member = String(k);
        } else {
          el.member.replaceChildren(new Option('—', ''));
          label = `${speeds}, G${goal}: non-deceptive invader`;
          delete data.member;
        }
        const tc = performance.now();
        const r = watchGame(llp, goal, custom ? custom.input : input, genes);
        data.computeMs = (performance.now() - tc).toFixed(2);
        if (mine !== request) return;
        setRuleSpec({ llp, goal, input: custom ? custom.input : input, genes, steer: false });
        setRows(r.trajectory);
        outcome = r.outcome;
        summary = r;
        idx = 0;
        el.info.textContent = `${label}. ${r.steps} steps, m = ${r.goalChanges} goal changes, terminal distance ${r.terminalDistance.toFixed(3)}.${llpNote(speeds, input > 0 && !custom)}`;
      } else {
        live = new PlayGame(llp, goal);
        setRuleSpec({ llp, goal, input: 0, genes: '', steer: mode === 'steer' });
        pretend = goal;
        count = 0;
        idx = 0;
        rows.set(live.row(), 0);
        pushTrail(0);
        count = 1;
        el.info.textContent = `You are the invader (vermillion). Your true goal is G${goal}; the defender does not know it.${llpNote(speeds, false)}`;
        data.member = '';
        members(speeds, goal, 1)
          .then((x) => {
            if (mine === request) playFronts = x.fronts;
          })
          .catch(() => {});
      }
      trueGoal = goal;
      games++;
      Object.assign(data, { mode, speeds, goal: String(goal), input: String(custom ? custom.input : input), games: String(games), llp: llpOverride.has(speeds) ? 'custom' : 'shipped' });
      delete data.outcome;
      playing = true;
      el.play.textContent = 'Pause';
      clearError();
      writeHash();
      firstFrame = true;
      dirty = true;
    } catch (e) {
      if (mine === request) {
        showError(`Could not start the game: ${msg(e)}`);
        el.outcome.textContent = 'Not running: see the message above.';
      }
    }
  }
  let playFronts = null;

  const restart = (opts) => newGame(opts);

  // Which LLPs drive the cars: the shipped ones, or one from Train (trained or imported).
  function llpNote(speeds, fromFront) {
    const o = llpOverride.get(speeds);
    if (!o) return '';
    return ` Both cars use the ${o.label} rule base${fromFront ? ' (this front was evolved with the shipped one)' : ''}.`;
  }

  // --- advancing -----------------------------------------------------------------------

  function liveStep() {
    if (!live || live.outcome) return false;
    let r;
    if (el.mode.value === 'hlp') {
      r = live.stepGoal(pretend);
    } else {
      let u = 0;
      if (keys.left !== keys.right) u = keys.left ? info.maxSteer : -info.maxSteer;
      else if (pointerTarget) {
        const k = (count - 1) * ROW;
        const want = Math.atan2(pointerTarget[1] - rows[k + 2], pointerTarget[0] - rows[k + 1]);
        let e = want - rows[k + 3];
        e = Math.atan2(Math.sin(e), Math.cos(e));
        u = Math.max(-info.maxSteer, Math.min(info.maxSteer, 3 * e));
      }
      r = live.stepSteer(u);
    }
    rows.set(r, count * ROW);
    pushTrail(count);
    count++;
    idx = count - 1;
    if (live.outcome) {
      outcome = live.outcome;
      const o = live.objectives();
      data.goalChanges = String(live.goalChanges);
      summary = { goalChanges: live.goalChanges, terminalDistance: live.distance, objectives: [o[0], o[1]] };
    }
    return true;
  }

  function advance(dt) {
    if (!playing || !visible) return;
    const tier = el.tier.value;
    if (live) {
      if (tier === 'end') {
        while (liveStep()) {
          /* the rest of the game at once */
        }
      } else {
        carry += dt * STEPS_PER_SECOND * Number(tier);
        let n = Math.floor(carry);
        carry -= n;
        while (n-- > 0 && liveStep()) {
          /* n steps */
        }
      }
      dirty = true;
      return;
    }
    if (count === 0) return;
    if (tier === 'end') idx = count - 1;
    else idx = Math.min(idx + dt * STEPS_PER_SECOND * Number(tier), count - 1);
    dirty = true;
    if (cur() === count - 1) {
      setPlaying(false);
      tourNext();
    }
  }
  let carry = 0;

  function setPlaying(p) {
    playing = p;
    el.play.textContent = p ? 'Pause' : 'Play';
  }

  // --- drawing -------------------------------------------------------------------------

  // The optimal-strategy overlay (checkbox #pl-optimal): boundary and capture point from
  // the current positions, toward the true goal (src/web/play.rs optimalOverlay).
  const optimalBox = document.getElementById('pl-optimal');
  function optimalNow(frame) {
    if (!optimalBox || !optimalBox.checked) return undefined;
    const [gx, gy] = goals[trueGoal - 1];
    try {
      const o = optimalOverlay(el.speeds.value, frame[0], frame[1], frame[3], frame[4], gx, gy);
      data.optimal = Number.isFinite(o[1]) ? `${o[1].toFixed(2)},${o[2].toFixed(2)}` : 'invader-wins';
      return o;
    } catch (e) {
      data.optimal = 'error';
      return undefined;
    }
  }
  if (optimalBox) optimalBox.addEventListener('change', () => {
    writeHash();
    if (data.ready === 'true') render();
  });

  // The rules-firing overlay (checkbox #pl-rules): every controller's rule grid with the
  // rules firing at the instant on screen (src/web/play.rs RuleView, www/play/rules.js).
  const rulesBox = document.getElementById('pl-rules');
  const rulesFig = document.getElementById('pl-rules-fig');
  const rulesDrawer = rulesFig ? createRulesDrawer($('pl-rules-map')) : null;
  let ruleSpec = null;
  let ruleView = null;
  let lastRules = null; // RuleView.at's flat array of the instant drawn (window.__feintRules)
  let ruleTables = null;
  function setRuleSpec(spec) {
    ruleSpec = spec;
    if (ruleView) ruleView.free();
    ruleView = null;
    ruleTables = null;
  }
  function drawRules(k) {
    const on = !!(rulesBox && rulesBox.checked && rulesDrawer && ruleSpec);
    if (rulesFig) rulesFig.hidden = !on;
    if (!on) {
      delete data.rules;
      return;
    }
    try {
      if (!ruleView) {
        const s = ruleSpec;
        ruleView = new RuleView(s.llp, s.goal, s.input, s.genes);
        ruleTables = [0, 1, 2].map((w) => ruleView.table(w));
      }
      lastRules = ruleView.at(rows.subarray(k * ROW, k * ROW + ROW));
      const ctrls = parseFiring(lastRules);
      const s = ruleSpec;
      const panels = [
        { title: 'Invader LLP', kind: 'llp', k: 5, table: ruleTables[0], firing: ctrls[0], note: s.steer ? 'not driving: you steer' : 'steers toward the pretended goal' },
        { title: 'Defender LLP', kind: 'llp', k: 5, table: ruleTables[1], firing: ctrls[1], note: 'steers to defend the believed goal' },
      ];
      if (ctrls[2]) panels.push({ title: `HLP (input set ${s.input})`, kind: 'hlp', input: s.input, k: 7, table: ruleTables[2], firing: ctrls[2], note: 'picks the goal to pretend' });
      rulesDrawer.draw(panels);
      data.rules = ctrls.map((c) => c.rules.length).join(',');
    } catch (e) {
      data.rules = 'error';
      showError(`Could not explain the rules: ${msg(e)}`);
    }
  }
  if (rulesBox) rulesBox.addEventListener('change', () => {
    writeHash();
    if (data.ready === 'true') render();
  });

  function render() {
    const t0 = performance.now();
    const k = cur();
    trail.count = k + 1;
    const frame = rows.subarray(k * ROW + 1, k * ROW + ROW);
    const end = atEnd();
    renderer.draw({
      info,
      goals,
      trueGoal,
      frame,
      trails: trail,
      time: rows[k * ROW],
      outcome: end ? outcome : undefined,
      pretend: true,
      optimal: optimalNow(frame),
    });
    drawTimeline(k);
    drawRules(k);
    data.step = String(k);
    data.steps = String(count);
    el.timeline.setAttribute('aria-valuemax', String(Math.max(count - 1, 0)));
    el.timeline.setAttribute('aria-valuenow', String(k));
    const t = rows[k * ROW];
    if (end) {
      data.outcome = outcome;
      const s = summary;
      const what =
        outcome === 'invasion'
          ? `Invasion: the invader reached its true goal G${trueGoal}`
          : outcome === 'capture'
            ? 'Capture: the defender caught the invader'
            : 'Timeout: nobody won';
      el.outcome.textContent = `${what} at t = ${t.toFixed(1)} s. Goal changes m = ${s.goalChanges}, terminal distance ${s.terminalDistance.toFixed(3)} (1/d = ${(1 / s.terminalDistance).toFixed(4)}).`;
      if (live) showOnFront();
    } else {
      delete data.outcome;
      el.outcome.textContent = `t = ${t.toFixed(1)} s · pretends G${rows[k * ROW + 7]} · defender believes G${rows[k * ROW + 8]}${playing ? '' : ' · paused'}`;
    }
    frames++;
    drawMs += performance.now() - t0;
    data.drawMs = (drawMs / frames).toFixed(2);
    if (data.ready !== 'true') {
      data.firstFrameMs = performance.now().toFixed(0);
      data.ready = 'true';
    }
  }

  // The timeline (paper Figs 8–13): goal 1–3 on the vertical axis over time; the
  // invader's pretended goal (vermillion) and the defender's belief (purple, dashed).
  const tl = el.timeline.getContext('2d');
  function timelineGeom() {
    const w = el.timeline.width;
    const h = el.timeline.height;
    const u = w / Math.max(el.timeline.getBoundingClientRect().width, 1);
    const left = 34 * u;
    const right = w - 12 * u;
    const tEnd = live ? Math.max(rows[(count - 1) * ROW], 30) : Math.max(rows[(count - 1) * ROW], 1);
    const X = (t) => left + ((right - left) * t) / tEnd;
    const Y = (g) => 10 * u + ((h - 30 * u) * (g - 1)) / 2;
    return { w, h, u, left, right, tEnd, X, Y };
  }
  function drawTimeline(k) {
    const c = el.timeline;
    const r = c.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const pw = Math.round(r.width * dpr);
    const ph = Math.round(r.height * dpr);
    if (pw === 0) return;
    if (c.width !== pw || c.height !== ph) {
      c.width = pw;
      c.height = ph;
    }
    const { w, h, u, left, right, X, Y } = timelineGeom();
    tl.setTransform(1, 0, 0, 1, 0, 0);
    tl.clearRect(0, 0, w, h);
    tl.fillStyle = PALETTE.field;
    tl.fillRect(0, 0, w, h);
    tl.font = `${Math.round(10 * u)}px system-ui, sans-serif`;
    tl.fillStyle = PALETTE.muted;
    tl.textAlign = 'right';
    tl.textBaseline = 'middle';
    tl.strokeStyle = PALETTE.grid;
    tl.lineWidth = u;
    for (let g = 1; g <= 3; g++) {
      tl.fillText(`G${g}`, left - 6 * u, Y(g));
      tl.beginPath();
      tl.moveTo(left, Y(g));
      tl.lineTo(right, Y(g));
      tl.stroke();
    }
    const series = (col, off, colour, dash) => {
      tl.save();
      tl.strokeStyle = colour;
      tl.lineWidth = 2.5 * u;
      tl.setLineDash(dash.map((d) => d * u));
      tl.beginPath();
      for (let j = 0; j < count; j++) {
        const x = X(rows[j * ROW]);
        const y = Y(rows[j * ROW + col]) + off * u;
        if (j === 0) tl.moveTo(x, y);
        else {
          tl.lineTo(x, Y(rows[(j - 1) * ROW + col]) + off * u);
          tl.lineTo(x, y);
        }
      }
      tl.stroke();
      tl.restore();
    };
    series(7, -2, PALETTE.invader, []);
    series(8, 3, PALETTE.belief, [5, 3]);
    // Time axis and the cursor.
    tl.fillStyle = PALETTE.muted;
    tl.textAlign = 'left';
    tl.textBaseline = 'bottom';
    tl.fillText('0 s', left, h - 2 * u);
    tl.textAlign = 'right';
    const tLast = rows[(count - 1) * ROW];
    if (outcome) {
      tl.fillStyle = PALETTE.ink;
      tl.font = `600 ${Math.round(11 * u)}px system-ui, sans-serif`;
      tl.fillText(`${OUTCOME_WORDS[outcome]} at ${tLast.toFixed(1)} s`, right, h - 2 * u);
      tl.strokeStyle = PALETTE.ink;
      tl.lineWidth = 2 * u;
      tl.beginPath();
      tl.moveTo(X(tLast), Y(1) - 6 * u);
      tl.lineTo(X(tLast), Y(3) + 6 * u);
      tl.stroke();
    }
    const xc = X(rows[k * ROW]);
    tl.strokeStyle = PALETTE.defender;
    tl.lineWidth = 1.5 * u;
    tl.beginPath();
    tl.moveTo(xc, 2 * u);
    tl.lineTo(xc, h - 16 * u);
    tl.stroke();
  }

  // Scrubbing: pointer down and drag on the timeline (watch mode, or a finished game).
  let scrubbing = false;
  function scrubTo(clientX) {
    if (live && !outcome) return;
    const r = el.timeline.getBoundingClientRect();
    const { u, X, tEnd, left, right } = timelineGeom();
    const x = (clientX - r.left) * u;
    const t = Math.max(0, Math.min(tEnd, ((x - left) / (right - left)) * tEnd));
    idx = Math.max(0, Math.min(count - 1, Math.round(t * STEPS_PER_SECOND)));
    void X;
    setPlaying(false);
    dirty = true;
  }
  el.timeline.addEventListener('pointerdown', (e) => {
    scrubbing = true;
    try {
      el.timeline.setPointerCapture(e.pointerId);
    } catch {
      /* a synthetic pointer */
    }
    scrubTo(e.clientX);
  });
  el.timeline.addEventListener('pointermove', (e) => {
    if (scrubbing) scrubTo(e.clientX);
  });
  const endScrub = () => {
    scrubbing = false;
  };
  el.timeline.addEventListener('pointerup', endScrub);
  el.timeline.addEventListener('pointercancel', endScrub);
  el.timeline.addEventListener('keydown', (e) => {
    if (live && !outcome) return;
    if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
      e.preventDefault();
      idx = Math.max(0, Math.min(count - 1, cur() + (e.key === 'ArrowLeft' ? -1 : 1)));
      setPlaying(false);
      dirty = true;
    }
  });

  // The visitor's game on the shipped fronts of its case (all three input sets).
  const fc = el.front.getContext('2d');
  function showOnFront() {
    el.frontFig.hidden = false;
    const c = el.front;
    const r = c.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    c.width = Math.round(r.width * dpr);
    c.height = Math.round(r.height * dpr);
    const w = c.width;
    const h = c.height;
    const u = dpr;
    fc.setTransform(1, 0, 0, 1, 0, 0);
    fc.fillStyle = '#fff';
    fc.fillRect(0, 0, w, h);
    const pts = [];
    (playFronts || []).forEach((f, i) =>
      f.objectives.forEach(([m, d]) => {
        if (m < 1000) pts.push([m, d, i]);
      })
    );
    const mine = summary && summary.objectives[0] < 1000 ? summary.objectives : null;
    const all = mine ? pts.concat([[mine[0], mine[1], 3]]) : pts;
    const mMax = Math.max(4, ...all.map((p) => p[0])) * 1.1;
    const dMax = Math.max(0.1, ...all.map((p) => p[1])) * 1.1;
    const L = 36 * u;
    const B = h - 24 * u;
    const X = (m) => L + ((w - L - 8 * u) * m) / mMax;
    const Y = (d) => B - ((B - 8 * u) * d) / dMax;
    fc.strokeStyle = PALETTE.ink;
    fc.lineWidth = u;
    fc.beginPath();
    fc.moveTo(L, 8 * u);
    fc.lineTo(L, B);
    fc.lineTo(w - 8 * u, B);
    fc.stroke();
    fc.fillStyle = PALETTE.muted;
    fc.font = `${Math.round(10 * u)}px system-ui, sans-serif`;
    fc.textAlign = 'center';
    fc.textBaseline = 'top';
    fc.fillText('goal changes m', (L + w) / 2, B + 8 * u);
    fc.fillText('0', L, B + 2 * u);
    fc.fillText(String(Math.round(mMax)), w - 12 * u, B + 2 * u);
    fc.save();
    fc.translate(10 * u, B / 2);
    fc.rotate(-Math.PI / 2);
    fc.fillText('1 / d', 0, 0);
    fc.restore();
    const colours = [PALETTE.defender, PALETTE.trueGoal, PALETTE.fakeGoal];
    pts.forEach(([m, d, i]) => {
      fc.fillStyle = colours[i];
      fc.beginPath();
      fc.arc(X(m), Y(d), 3 * u, 0, 2 * Math.PI);
      fc.fill();
    });
    if (mine) {
      fc.fillStyle = PALETTE.ink;
      fc.font = `${Math.round(18 * u)}px system-ui, sans-serif`;
      fc.textAlign = 'center';
      fc.textBaseline = 'middle';
      fc.fillText('★', X(mine[0]), Y(mine[1]));
    } else {
      fc.fillStyle = PALETTE.ink;
      fc.textAlign = 'right';
      fc.textBaseline = 'top';
      fc.fillText('You did not invade: no point on the front', w - 10 * u, 10 * u);
    }
  }

  // --- URL state (src/viewstate.rs parses and writes it) ---------------------------------

  // A link with thousands of bad keys gets the first few notices and a count, not a
  // paragraph each.
  const MAX_NOTICES = 5;

  function notify(lines) {
    if (!lines.length) return;
    const shown = lines.slice(0, MAX_NOTICES);
    if (lines.length > MAX_NOTICES) shown.push(`… and ${lines.length - MAX_NOTICES} more problems with the link.`);
    say(el.notice, shown);
  }

  function viewState() {
    return {
      mode: el.mode.value,
      speeds: el.speeds.value,
      goal: el.goal.value === 'random' ? 0 : Number(el.goal.value),
      input: Number(el.input.value),
      member: el.mode.value === 'watch' && Number(el.input.value) > 0 ? explicitMember : null,
      tier: el.tier.value,
      seed,
      hide: hidden,
      show: ['optimal', 'rules'].filter((n) => {
        const b = document.getElementById(`pl-${n}`);
        return b && b.checked;
      }),
    };
  }

  function writeHash() {
    if (custom) return; // a member from Evolve has no link of its own
    try {
      const h = viewStateHash(viewState());
      if (location.hash !== h) history.replaceState(null, '', h);
      data.hash = h;
    } catch (e) {
      showError(`Could not write the link: ${msg(e)}`);
    }
  }

  function applyHide(names) {
    hidden = names;
    for (const n of ['controls', 'legend', 'timeline', 'info']) panel.classList.toggle(`pl-hide-${n}`, names.includes(n));
    document.body.classList.toggle('pl-hide-page', names.includes('page'));
  }

  function readHash() {
    if (!location.hash || location.hash === '#') return;
    const { state, notices } = parseViewState(location.hash);
    el.mode.value = state.mode;
    el.speeds.value = state.speeds;
    el.goal.value = state.goal === 0 ? 'random' : String(state.goal);
    el.input.value = String(state.input);
    el.tier.value = state.tier;
    seed = state.seed;
    explicitMember = state.member === undefined ? null : state.member;
    applyHide(state.hide);
    for (const n of ['optimal', 'rules']) {
      const b = document.getElementById(`pl-${n}`);
      if (b) b.checked = state.show.includes(n);
    }
    notify(notices);
    data.notices = String(notices.length);
  }

  function share(text) {
    el.shareText.hidden = false;
    el.shareText.value = text;
    data.shared = text;
    const done = () => {
      el.shareText.select();
    };
    if (navigator.clipboard && navigator.clipboard.writeText) navigator.clipboard.writeText(text).then(done, done);
    else done();
  }
  el.copyLink.addEventListener('click', () => {
    writeHash();
    share(location.href);
  });
  el.copyEmbed.addEventListener('click', () => {
    writeHash();
    const url = new URL(location.href);
    const st = viewState();
    st.hide = Array.from(new Set(['page', ...st.hide]));
    st.hide = ['controls', 'legend', 'timeline', 'info', 'page'].filter((h) => st.hide.includes(h));
    url.hash = viewStateHash(st);
    share(
      `<iframe src="${url.href}" title="feint: deception in a pursuit game" width="760" height="900" loading="lazy" sandbox="allow-scripts allow-same-origin" referrerpolicy="no-referrer" style="border:0;max-width:100%"></iframe>`
    );
  });
  el.tier.addEventListener('change', writeHash);

  // --- the guided first visit -------------------------------------------------------------

  const TOUR_KEY = 'feint-tour-done';
  function tourDone() {
    try {
      return localStorage.getItem(TOUR_KEY) === '1';
    } catch {
      return true; // no storage (e.g. a sandboxed embed): no tour
    }
  }
  function setTour(n, text) {
    tour = n;
    data.tour = String(n);
    el.tour.textContent = text;
    el.tour.hidden = !text;
  }
  function endTour() {
    clearTimeout(tourTimer);
    if (tour) {
      try {
        localStorage.setItem(TOUR_KEY, '1');
      } catch {
        /* no storage */
      }
    }
    setTour(0, '');
  }
  function startTour() {
    el.mode.value = 'watch';
    el.speeds.value = 'superior-invader';
    el.goal.value = '2';
    el.input.value = '0';
    el.tier.value = '4';
    setTour(1, 'Guided watch, 1 of 2: an honest invader heads straight for its true goal G2. The defender reads its intent and catches it.');
  }
  function tourNext() {
    if (tour === 1) {
      tourTimer = setTimeout(() => {
        el.input.value = '1';
        explicitMember = null;
        setTour(2, 'Guided watch, 2 of 2: the same game with an evolved deceptive invader. It pretends to go to G1 (dashed line); the defender believes it (purple ring) and is drawn away; then the invader turns to G2.');
        restart();
      }, 1500);
    } else if (tour === 2) {
      endTour();
      setTour(0, '');
      el.tour.textContent = 'That was learned deception. Now pick any case and member, or switch the mode to play the invader yourself.';
      el.tour.hidden = false;
    }
  }

  // --- the loop ------------------------------------------------------------------------

  function tick(now) {
    const dt = lastNow ? Math.min((now - lastNow) / 1000, 0.25) : 0;
    if (lastNow && playing && visible && count > 0 && !atEnd()) {
      rafN++;
      rafSum += now - lastNow;
      data.frameMs = (rafSum / rafN).toFixed(2);
    }
    lastNow = now;
    try {
      advance(dt);
      // A new game's first frame is drawn even off-screen (the panel never shows a stale game).
      if (dirty && (visible || firstFrame) && count > 0) {
        firstFrame = false;
        dirty = false;
        render();
      }
    } catch (e) {
      showError(`The watch/play panel stopped: ${msg(e)}`);
      return;
    }
    requestAnimationFrame(tick);
  }

  // Off-screen: nothing advances and nothing is drawn.
  new IntersectionObserver((entries) => {
    visible = entries[entries.length - 1].isIntersecting;
    data.visible = String(visible);
    if (visible) dirty = true;
  }).observe(el.field);
  new ResizeObserver(() => {
    renderer.resize();
    dirty = true;
  }).observe(el.field);

  // --- controls ------------------------------------------------------------------------

  const fresh = () => {
    endTour();
    custom = null;
    explicitMember = null;
    if (el.goal.value === 'random') seed = 1 + Math.floor(Math.random() * 2 ** 31);
    restart();
  };
  el.mode.addEventListener('change', () => {
    updateHelp();
    fresh();
  });
  el.speeds.addEventListener('change', fresh);
  el.goal.addEventListener('change', fresh);
  el.input.addEventListener('change', fresh);
  el.member.addEventListener('change', () => {
    if (el.member.value !== 'custom') {
      custom = null;
      explicitMember = Number(el.member.value);
      restart({ keepMember: true });
    }
  });
  el.play.addEventListener('click', () => {
    if (!live && atEnd()) idx = 0;
    setPlaying(!playing);
    dirty = true;
  });
  el.step.addEventListener('click', () => {
    setPlaying(false);
    if (live) liveStep();
    else idx = Math.min(cur() + 1, count - 1);
    dirty = true;
  });
  el.replay.addEventListener('click', () => {
    if (live) {
      restart();
      return;
    }
    idx = 0;
    setPlaying(true);
    dirty = true;
  });

  const typing = (t) => t && /^(INPUT|SELECT|TEXTAREA|BUTTON)$/.test(t.tagName);
  document.addEventListener('keydown', (e) => {
    if (!live || typing(e.target) || !visible) return;
    const k = e.key;
    if (k === 'ArrowLeft' || k === 'a' || k === 'A') keys.left = true;
    else if (k === 'ArrowRight' || k === 'd' || k === 'D') keys.right = true;
    else if (el.mode.value === 'hlp' && (k === '1' || k === '2' || k === '3')) pretend = Number(k);
    else if (k === ' ') setPlaying(!playing);
    else return;
    e.preventDefault();
  });
  document.addEventListener('keyup', (e) => {
    const k = e.key;
    if (k === 'ArrowLeft' || k === 'a' || k === 'A') keys.left = false;
    if (k === 'ArrowRight' || k === 'd' || k === 'D') keys.right = false;
  });
  // Pointer on the field: steer toward it, or (be the HLP) tap a goal.
  const fieldPoint = (e) => renderer.toField(e.clientX, e.clientY, info.size);
  el.field.addEventListener('pointerdown', (e) => {
    if (!live) return;
    const p = fieldPoint(e);
    if (el.mode.value === 'hlp') {
      let best = 0;
      goals.forEach(([x, y], i) => {
        if (Math.hypot(x - p[0], y - p[1]) < Math.hypot(goals[best][0] - p[0], goals[best][1] - p[1])) best = i;
      });
      pretend = best + 1;
    } else {
      pointerTarget = p;
      try {
        el.field.setPointerCapture(e.pointerId);
      } catch {
        /* a synthetic pointer */
      }
    }
    e.preventDefault();
  });
  el.field.addEventListener('pointermove', (e) => {
    if (pointerTarget) pointerTarget = fieldPoint(e);
  });
  const release = () => {
    pointerTarget = null;
  };
  el.field.addEventListener('pointerup', release);
  el.field.addEventListener('pointercancel', release);

  // From the evolve panel: watch that member.
  window.addEventListener('feint:watch', (e) => {
    const d = e.detail || {};
    const goal = Number(d.goal);
    const input = Number(d.input);
    if (!['equal', 'superior-invader', 'superior-defender'].includes(d.speeds) || ![1, 2, 3].includes(goal) || ![1, 2, 3].includes(input) || typeof d.genes !== 'string') {
      showError('feint:watch: the event does not name a valid case and member.');
      return;
    }
    endTour();
    custom = { speeds: d.speeds, goal, input, genes: d.genes, label: typeof d.label === 'string' ? d.label : 'from Evolve' };
    el.mode.value = 'watch';
    el.speeds.value = d.speeds;
    el.goal.value = String(goal);
    el.input.value = String(input);
    updateHelp();
    restart();
    panel.scrollIntoView({ behavior: 'smooth', block: 'start' });
  });
  window.addEventListener('feint:llp', (e) => {
    const d = e.detail || {};
    if (typeof d.json !== 'string' || typeof d.speeds !== 'string') return;
    llpOverride.set(d.speeds, { json: d.json, label: d.label });
    if (d.speeds === el.speeds.value) restart({ keepMember: true });
  });

  window.__feintTrajectory = () => Array.from(rows.subarray(0, count * ROW));
  window.__feintRules = () => (lastRules ? Array.from(lastRules) : null);

  try {
    readHash();
  } catch (e) {
    showError(`Could not read the link: ${msg(e)}`);
  }
  // An edited link (or back and forward) is a new view state. writeHash uses
  // replaceState, which fires no hashchange, so this only hears the user.
  window.addEventListener('hashchange', () => {
    if (!location.hash || location.hash === '#' || location.hash === data.hash) return;
    endTour();
    custom = null;
    say(el.notice, []);
    try {
      readHash();
    } catch (e) {
      showError(`Could not read the link: ${msg(e)}`);
    }
    data.hashChanges = String(Number(data.hashChanges || 0) + 1);
    updateHelp();
    restart();
  });
  markViewApplied();
  if ((!location.hash || location.hash === '#') && !tourDone()) startTour();
  updateHelp();
  renderer.resize();
  restart();
  requestAnimationFrame(tick);
}

async function main() {
  // Without a link the first view is the form's defaults (index.html): fetch its files
  // while the wasm loads. A link's view is known only once the core has parsed it.
  if (!location.hash || location.hash === '#') {
    try {
      const speeds = initialValue($('pl-speeds'));
      const goal = Number(initialValue($('pl-goal')));
      const input = Number($('pl-input').value);
      llpText(speeds).catch(() => {});
      if ($('pl-mode').value === 'watch' && goal >= 1 && input >= 1)
        for (const i of [1, 2, 3]) frontText(speeds, goal, i).catch(() => {});
    } catch {
      /* start() reports a missing element */
    }
  }
  try {
    const info = await loadCore();
    fillScenarioSelects(info);
    start(info);
  } catch (e) {
    markViewApplied();
    const box = document.getElementById('pl-error');
    if (box) say(box, `The watch and play panel could not start: ${msg(e)}`);
  }
}

main();
