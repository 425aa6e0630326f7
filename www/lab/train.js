// Train mode: FACL training of both LLPs in a worker (train-worker.js), drawn as
// it goes: moving outcome rates, the capture error against the optimal capture point
// (paper Fig. 4) every N epochs, and the actor's steering surface as a heat map over two
// chosen inputs. The result exports as a feint-llp file (the native format) and, with
// "Use in Play and Evolve", is announced with a 'feint:llp' CustomEvent on window:
// detail = {speeds, json, label} (evolve.js and the playground listen for it).
//
// Contract with the e2e tests (xtask/src/e2e/evolve_tests.rs), on #train-panel's dataset:
//   status         idle | running | done | stopped | failed
//   epoch, epochs  progress; captureError  the last worst capture error ('none' when a
//                  goal was not captured); captureTests  how many were run;
//   heatFrames     heat-map redraws
//   imported       the speeds of the last imported rule base; importError its message
// and ids in index.html (section #train-panel): tr-*.

import { grouped } from '../lib/charts.js';
import { $, errorText, showError as say, reportError, download } from '../lib/dom.js';
import { llpInputs, CELLS, drawTrainCharts } from './train-display.js';
import { readTrainForm } from './train-form.js';
import { createImport } from './train-import.js';

// `info` is the core's fieldInfo() (www/lib/core.js): the steering limit scales the heat map.
export function startTrainPanel(info) {
  const MAX_STEER = info.maxSteer;
  const INPUTS = llpInputs(info);
  const panel = $('train-panel');
  const data = panel.dataset;
  const el = {
    speeds: $('tr-speeds'),
    epochs: $('tr-epochs'),
    seed: $('tr-seed'),
    wi: $('tr-wi'),
    wd: $('tr-wd'),
    every: $('tr-every'),
    start: $('tr-start'),
    stop: $('tr-stop'),
    exportBtn: $('tr-export'),
    use: $('tr-use'),
    status: $('tr-status'),
    progress: $('tr-progress'),
    error: $('tr-error'),
    capture: $('tr-capture'),
    curve: $('tr-curve'),
    errorChart: $('tr-error-chart'),
    agent: $('tr-agent'),
    x: $('tr-x'),
    y: $('tr-y'),
    heat: $('tr-heat'),
    bar: $('tr-heat-bar'),
    fixed: $('tr-fixed'),
    json: $('tr-json'),
  };

  let worker = null;
  let run = null; // {settings, rates: [[e, c, i, t]], tests: [...], epoch, epochs, json}
  let surface = null; // {values, n, agent, x, y}
  let dirty = true;
  let heatFrames = 0;
  let surfaceAsked = 0;
  let surfacePending = false;

  // One slider per input for the values held fixed; the two on the axes are disabled.
  const sliders = INPUTS.map((inp, k) => {
    const label = document.createElement('label');
    const text = document.createElement('span');
    const range = document.createElement('input');
    range.type = 'range';
    range.id = `tr-fix-${k}`;
    range.min = String(inp.min);
    range.max = String(inp.max);
    range.step = String((inp.max - inp.min) / 200);
    range.value = String(inp.value);
    const out = document.createElement('output');
    out.htmlFor = range.id;
    label.append(text, range, out);
    el.fixed.append(label);
    const show = () => {
      text.textContent = `${inp.short} = `;
      out.textContent = Number(range.value).toFixed(2);
    };
    show();
    range.addEventListener('input', () => {
      show();
      askSurface();
    });
    return { range, label };
  });
  for (const sel of [el.x, el.y]) {
    INPUTS.forEach((inp, k) => {
      const o = document.createElement('option');
      o.value = String(k);
      o.textContent = inp.name;
      sel.append(o);
    });
  }
  el.x.value = '3';
  el.y.value = '2';

  function setStatus(s) {
    data.status = s;
    el.start.disabled = s === 'running';
    el.stop.disabled = s !== 'running';
    const has = !!(run && run.json && run.epoch > 0);
    el.exportBtn.disabled = !has || s === 'running';
    el.use.disabled = !has || s === 'running';
    for (const k of ['speeds', 'epochs', 'seed', 'wi', 'wd', 'every']) el[k].disabled = s === 'running';
  }

  const showError = (text) => say(el.error, text);

  function axesOk() {
    const x = Number(el.x.value);
    const y = Number(el.y.value);
    sliders.forEach((s, k) => {
      s.range.disabled = k === x || k === y;
      s.label.classList.toggle('tr-axis', k === x || k === y);
    });
    return x !== y;
  }

  function askSurface() {
    if (!worker || !run) return;
    if (!axesOk()) return;
    if (surfacePending) {
      surfaceAsked++;
      return;
    }
    surfacePending = true;
    surfaceAsked = 0;
    worker.postMessage({
      type: 'surface',
      agent: el.agent.value,
      x: Number(el.x.value),
      y: Number(el.y.value),
      fixed: sliders.map((s) => Number(s.range.value)),
      n: CELLS,
    });
  }

  function captureText(t) {
    const goals = t.cases
      .map((c) => (c.outcome === 'capture' ? `G${c.goal} ${c.distanceToOptimal == null ? '?' : c.distanceToOptimal.toFixed(2)}` : `G${c.goal} not captured (${c.outcome})`))
      .join(', ');
    const worst = t.worst == null ? 'not every goal was captured' : `worst ${t.worst.toFixed(2)}`;
    return `Capture error against the optimal capture point at epoch ${t.epoch}: ${worst} (${goals}).`;
  }

  function onMessage(m) {
    switch (m.type) {
      case 'ready':
        break;
      case 'progress':
        if (!run) break;
        run.rates.push(...m.rates);
        run.tests.push(...m.tests);
        run.epoch = m.epoch;
        run.epochsPerS = m.epochsPerS;
        run.window = m.window;
        if (run.tests.length) {
          const t = run.tests[run.tests.length - 1];
          el.capture.textContent = captureText(t);
          data.captureError = t.worst == null ? 'none' : String(t.worst);
          data.captureTests = String(run.tests.length);
        }
        data.epoch = String(m.epoch);
        data.epochs = String(m.epochs);
        el.progress.max = m.epochs;
        el.progress.value = m.epoch;
        el.status.textContent = `Training ${run.settings.speeds}: epoch ${m.epoch} of ${m.epochs}, ${grouped(m.epochsPerS)} epochs/s.`;
        if (performance.now() - (run.lastSurface || 0) > 700) {
          run.lastSurface = performance.now();
          askSurface();
        }
        dirty = true;
        break;
      case 'done':
        if (!run) break;
        run.json = m.json;
        el.json.value = m.json;
        setStatus(m.stopped ? 'stopped' : 'done');
        el.status.textContent = `${m.stopped ? 'Stopped' : 'Done'}: ${run.epoch} epochs of ${run.settings.speeds} in ${((performance.now() - run.t0) / 1000).toFixed(1)} s. Export the rule base, or use it in Play and Evolve.`;
        askSurface();
        dirty = true;
        break;
      case 'surface':
        surfacePending = false;
        surface = m.values ? m : null;
        dirty = true;
        if (surfaceAsked > 0) askSurface();
        break;
      case 'error':
        if (m.user) {
          showError(m.message);
          setStatus(run && run.json ? 'stopped' : 'idle');
        } else {
          showError(m.message);
          reportError(m.message);
          setStatus('failed');
        }
        break;
      default:
        break;
    }
  }

  function ensureWorker() {
    if (worker) return worker;
    // From www/ down, so that it also holds from dist's bundle (xtask/src/bundle.rs).
    worker = new Worker(new URL('../lab/train-worker.js', import.meta.url), { type: 'module' });
    worker.onmessage = (e) => onMessage(e.data);
    worker.onerror = (e) => {
      e.preventDefault();
      const text = `The train worker failed: ${e.message || 'its script could not run'}`;
      showError(text);
      reportError(text);
      setStatus('failed');
      worker = null;
    };
    return worker;
  }

  el.start.addEventListener('click', () => {
    showError('');
    let s;
    try {
      s = readTrainForm(el);
    } catch (e) {
      showError(errorText(e));
      return;
    }
    run = { settings: s, rates: [], tests: [], epoch: 0, epochs: s.epochs, json: null, t0: performance.now() };
    surface = null;
    el.capture.textContent = 'The capture test runs every ' + s.every + ' epochs.';
    delete data.captureError;
    data.captureTests = '0';
    setStatus('running');
    ensureWorker().postMessage({ type: 'start', ...s });
    dirty = true;
  });
  el.stop.addEventListener('click', () => worker && worker.postMessage({ type: 'stop' }));
  el.exportBtn.addEventListener('click', () => {
    if (!run || !run.json) return;
    download(run.json, `llp-${run.settings.speeds}-seed${run.settings.seed}.json`);
  });
  el.use.addEventListener('click', () => {
    if (!run || !run.json) return;
    const s = run.settings;
    const label = `${run.epoch} epochs, seed ${s.seed}, W_I ${s.wi}, W_D ${s.wd}`;
    window.dispatchEvent(new CustomEvent('feint:llp', { detail: { speeds: s.speeds, json: run.json, label } }));
    el.status.textContent = `The ${s.speeds} rule base (${label}) is now offered to Play and Evolve.`;
  });
  for (const sel of [el.agent, el.x, el.y]) sel.addEventListener('change', askSurface);

  createImport(el, data);

  function draw() {
    if (dirty) {
      dirty = false;
      drawTrainCharts(el, { run, surface, inputs: INPUTS, maxSteer: MAX_STEER });
      heatFrames++;
      data.heatFrames = String(heatFrames);
    }
    requestAnimationFrame(draw);
  }

  for (const c of [el.curve, el.errorChart, el.heat, el.bar]) new ResizeObserver(() => (dirty = true)).observe(c);
  axesOk();
  setStatus('idle');
  requestAnimationFrame(draw);
}
