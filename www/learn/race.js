// Chapter 1, the race: the visitor steers the invader to G1 at equal speeds; the learned
// defender reads the heading and usually wins. The game waits for the first input.

export default {
  title: 'The race',
  html: `<p>You are the <strong class="learn-inv">invader</strong>. Your true goal is <strong>G1</strong>, ringed in green. The <strong class="learn-def">defender</strong> wants to catch you (come within 1.0) before you reach it.</p>
<p>Both cars go at the same speed and turn with a limited steering angle. The defender does not know your goal: it guesses from where you head.</p>`,
  enter(ctx) {
    ctx.setView({ mode: 'steer', speeds: 'equal', goal: 1, tier: '1' });
    ctx.task('Try it: steer with ← → (or A / D), or hold the pointer or a finger on the field. Reach G1 without being caught.');
    return {
      ended(game) {
        if (game.outcome === 'invasion') ctx.judge(true, `You reached G1 at t = ${game.t.toFixed(1)} s. Most races at equal speeds end in a capture: the next chapter shows who can win from where.`);
        else if (game.outcome === 'capture') ctx.judge(false, `Caught at t = ${game.t.toFixed(1)} s. At equal speeds, a defender that reads your heading wins most races. Play again, or go on: the next chapter shows who can win from where.`);
        else ctx.judge(false, 'Time ran out before you reached G1. Play again.');
      },
    };
  },
};
