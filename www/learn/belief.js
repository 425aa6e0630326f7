// Chapter 3, the defender reads you: the visitor steers while the defender's belief
// (eq. 13, ringed in purple and on the timeline) follows the goal the invader approaches
// fastest. The try-it asks for a wrong belief held for two seconds.

const HOLD_S = 2;
const FROM_S = 1;

export default {
  title: 'The defender reads you',
  html: `<p>The defender never sees your goal. It believes in the goal you have most recently approached fastest (the paper's eq. 13), ringed in purple, and defends that one.</p>
<p>The timeline under the field shows, over time, the goal you head for and the goal the defender believes in. Here you are the faster car; your true goal is <strong>G2</strong>.</p>`,
  enter(ctx) {
    const { state, info } = ctx;
    const need = Math.round(HOLD_S / info.dt);
    let done = false;
    ctx.timeline(true);
    ctx.setView({ mode: 'steer', speeds: 'superior-invader', goal: 2, tier: '1' });
    ctx.task(`Try it: make the defender believe in a goal that is not G2 and keep it believing for ${HOLD_S} s. Steer with ← →, or hold the pointer on the field.`);
    return {
      started() {
        done = false;
      },
      // Every row since the last frame, not only the frames drawn: a fast tier skips many.
      frame(src, k) {
        if (done || !src.live || state.waiting || k + 1 < need) return;
        for (let j = k + 1 - need; j <= k; j++) if (src.at(j, 't') < FROM_S || src.at(j, 'belief') === state.trueGoal) return;
        done = true;
        ctx.judge(true, `The defender believed in G${src.at(k, 'belief')} for ${HOLD_S} s while your goal is G2: it read your heading, not your intent. That is what deception exploits.`);
      },
      ended() {
        if (!done) ctx.judge(false, `The defender believed in G2 all along (or never for ${HOLD_S} s running): head for another goal first. Play again.`);
      },
    };
  },
};
