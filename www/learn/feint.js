// Chapter 4, feint: the visitor is the higher-level policy (keys 1/2/3 or a tap on a
// goal picks the goal to pretend; the learned controller drives). The try-it asks for an
// invasion after a wrong belief; the game is scored on the case's evolved fronts.

const FROM_S = 1;

export default {
  title: 'Feint',
  html: `<p>Now you choose only <em>where to pretend to go</em>: press <kbd>1</kbd>, <kbd>2</kbd> or <kbd>3</kbd>, or tap a goal. The learned controller drives there (the dashed line). Your true goal is <strong>G2</strong>; the defender is slower.</p>
<p>A feint draws the defender toward the wrong goal, then turns. Evolution scores a game by its goal changes <var>m</var> (fewer is simpler) and its final distance <var>d</var> from the defender (larger is safer).</p>`,
  enter(ctx) {
    const { state } = ctx;
    ctx.front(true);
    ctx.setView({ mode: 'hlp', speeds: 'superior-invader', goal: 2, tier: '1' });
    ctx.task('Try it: make the defender believe in a wrong goal, then invade G2. Your game appears as a star beside the evolved ones.');
    return {
      ended(game, src) {
        // Every row of the game, not only the frames drawn: a fast tier skips many.
        let fooled = false;
        for (let k = 0; k < src.count && !fooled; k++) fooled = src.at(k, 't') >= FROM_S && src.at(k, 'belief') !== state.trueGoal;
        if (game.outcome === 'invasion' && fooled && game.m >= 1) ctx.judge(true, `A feint: the defender was fooled and you invaded with m = ${game.m} goal changes, 1/d = ${(1 / game.d).toFixed(4)}. Compare your star with the evolved fronts.`);
        else if (game.outcome === 'invasion') ctx.judge(false, 'You invaded, but the defender was never fooled: that was a race, not a feint. Pretend another goal first.');
        else if (fooled) ctx.judge(false, 'You fooled the defender but did not reach G2: turn back to G2 sooner.');
        else ctx.judge(false, 'The defender read you and caught you: pretend another goal first (press 1 or 3), then turn to G2 (press 2).');
      },
    };
  },
};
