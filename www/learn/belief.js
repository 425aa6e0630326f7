// Chapter 3, the defender reads you: the visitor steers while the defender's belief
// (eq. 13, ringed in purple and on the timeline) follows the goal the invader approaches
// fastest. The try-it asks for a wrong belief held for two seconds.

import { t } from '../lib/i18n.js';

const HOLD_S = 2;
const FROM_S = 1;

export default {
  get title() {
    return t('learn.belief.title');
  },
  get html() {
    return t('learn.belief.html');
  },
  enter(ctx) {
    const { state, info } = ctx;
    const need = Math.round(HOLD_S / info.dt);
    let done = false;
    ctx.timeline(true);
    ctx.setView({ mode: 'steer', speeds: 'superior-invader', goal: 2, tier: '1' });
    ctx.task(t('learn.belief.task', { hold: HOLD_S }));
    return {
      started() {
        done = false;
      },
      // Every row since the last frame, not only the frames drawn: a fast tier skips many.
      frame(src, k) {
        if (done || !src.live || state.waiting || k + 1 < need) return;
        for (let j = k + 1 - need; j <= k; j++) if (src.at(j, 't') < FROM_S || src.at(j, 'belief') === state.trueGoal) return;
        done = true;
        ctx.judge(true, t('learn.belief.yes', { goal: `G${src.at(k, 'belief')}`, hold: HOLD_S }));
      },
      ended() {
        if (!done) ctx.judge(false, t('learn.belief.no', { hold: HOLD_S }));
      },
    };
  },
};
