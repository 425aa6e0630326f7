// Chapter 2, who can win: the game is paused at its start; the visitor drags either car
// (or moves it with the arrow keys) and the optimal overlay (the dominance boundary and
// the optimal capture point, computed by the core) follows, for each speed scenario.

import { optimalOverlay } from '../pkg/feint.js';

const SCENARIOS = [
  ['equal', 'Equal speeds: the boundary is the bisector'],
  ['superior-invader', 'Faster invader: a Cartesian oval'],
  ['superior-defender', 'Faster defender: an Apollonius circle'],
];

export default {
  title: 'Who can win',
  html: `<p>With both cars playing perfectly, the race is decided at the start. The <strong>dominance boundary</strong> splits the field: the invader reaches every point on its side first, the defender every point on the other. The <strong>⊗</strong> marks the optimal capture point: where a perfect defender catches an invader heading for G1.</p>
<p>If G1 lies on the invader's side, the invader wins. The boundary's shape depends on the speeds.</p>`,
  enter(ctx) {
    const { state, info } = ctx;
    let speeds = 'equal';
    let pose = null;
    const group = document.createElement('fieldset');
    group.className = 'learn-choices';
    const legend = document.createElement('legend');
    legend.textContent = 'Speeds';
    group.append(legend);
    const show = () => ctx.setView({ mode: 'watch', speeds, goal: 1, input: 0, tier: '1', show: ['optimal'] });
    for (const [value, text] of SCENARIOS) {
      const label = document.createElement('label');
      const radio = document.createElement('input');
      radio.type = 'radio';
      radio.name = 'learn-speeds';
      radio.value = value;
      radio.checked = value === speeds;
      radio.id = `learn-speeds-${value}`;
      radio.addEventListener('change', () => {
        speeds = value;
        show();
      });
      label.append(radio, ` ${text}`);
      group.append(label);
    }
    ctx.control.append(group);
    ctx.task('Try it: drag the invader (vermilion) or the defender (blue), or focus the field and use the arrow keys (Shift moves the defender), until the invader wins the race to G1.');
    ctx.drag(true);
    show();
    return {
      started() {
        ctx.setPlaying(false);
        if (pose) state.pose = pose;
      },
      dropped(p) {
        pose = p;
        const [gx, gy] = info.goals[0];
        let wins;
        try {
          wins = optimalOverlay(state.view.speeds, p.xI, p.yI, p.xD, p.yD, gx, gy)[0] === 1;
        } catch {
          return;
        }
        if (wins) ctx.judge(true, 'From here the invader wins: G1 is on its side of the boundary, so it reaches G1 before any defender can cut it off.');
        else ctx.judge(false, 'The defender still wins from here: G1 is on its side of the boundary. Move the invader closer to G1, or the defender away.');
      },
    };
  },
};
