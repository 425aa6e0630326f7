// What other panels send the playground: 'feint:watch' {speeds, goal, input, genes,
// label, chapter} (the Evolve panel or a chapter: watch that member) and 'feint:llp'
// {speeds, json, label} (a rule base from Train drives the cars).
import { errorText } from '../lib/dom.js';

export function listenForPanels(el, state, info, { view, learn, loader, restart, updateHelp, showError, reducedMotion }) {
  // From the evolve panel: watch that member.
  const speedNames = info.speedScenarios.map((s) => s.name);
  window.addEventListener('feint:watch', (e) => {
    const d = e.detail || {};
    const goal = Number(d.goal);
    const input = Number(d.input);
    if (!speedNames.includes(d.speeds) || ![1, 2, 3].includes(goal) || ![1, 2, 3].includes(input) || typeof d.genes !== 'string') {
      showError('feint:watch: the event does not name a valid case and member.');
      return;
    }
    // A chapter that sent it keeps its view; from the Evolve panel it is the sandbox's.
    if (!d.chapter) learn.open(0, { keep: true });
    state.custom = { speeds: d.speeds, goal, input, genes: d.genes, label: typeof d.label === 'string' ? d.label : 'from Evolve' };
    view.set({ mode: 'watch', speeds: d.speeds, goal, input });
    updateHelp();
    restart();
    if (!d.chapter) el.panel.scrollIntoView({ behavior: reducedMotion() ? 'auto' : 'smooth', block: 'start' });
  });
  window.addEventListener('feint:llp', (e) => {
    const d = e.detail || {};
    if (typeof d.json !== 'string' || typeof d.speeds !== 'string') return;
    try {
      loader.useLlp(d.speeds, d.json, d.label);
    } catch (e) {
      showError(`The rule base sent to the panel is not usable: ${errorText(e)}`);
      return;
    }
    if (d.speeds === state.view.speeds) restart();
  });
}
