// Chapter 4, feint: the visitor is the higher-level policy (keys 1/2/3 or a tap on a
// goal picks the goal to pretend; the learned controller drives). The try-it asks for an
// invasion after a wrong belief; the game is scored on the case's evolved fronts.

import { t, num } from '../lib/i18n.js';

const FROM_S = 1;

export default {
  get title() {
    return t('learn.feint.title');
  },
  get html() {
    return t('learn.feint.html');
  },
  enter(ctx) {
    const { state } = ctx;
    ctx.front(true);
    ctx.setView({ mode: 'hlp', speeds: 'superior-invader', goal: 2, tier: '1' });
    ctx.task(t('learn.feint.task'));
    return {
      ended(game, src) {
        // Every row of the game, not only the frames drawn: a fast tier skips many.
        let fooled = false;
        for (let k = 0; k < src.count && !fooled; k++) fooled = src.at(k, 't') >= FROM_S && src.at(k, 'belief') !== state.trueGoal;
        if (game.outcome === 'invasion' && fooled && game.m >= 1) ctx.judge(true, t('learn.feint.yes', { count: game.m, inverse: num(1 / game.d, 4) }));
        else if (game.outcome === 'invasion') ctx.judge(false, t('learn.feint.race'));
        else if (fooled) ctx.judge(false, t('learn.feint.late'));
        else ctx.judge(false, t('learn.feint.caught'));
      },
    };
  },
};
