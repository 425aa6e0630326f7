// The guided first visit (#pl-tour): without a link, a first visit watches the honest
// invader being captured, then the evolved deceptive one invading; then it is done for
// good (localStorage). Without storage (a sandboxed embed) there is no tour.

const TOUR_KEY = 'feint-tour-done';
// The pause between the two games, ms.
const BETWEEN_MS = 1500;

/** `restart()` starts the game the controls describe; `el.tour` is the tour's line. */
export function createTour(el, state, restart) {
  const data = el.panel.dataset;
  let step = 0; // 1 the non-deceptive game, 2 the deceptive one, 0 off
  let timer = 0;

  function done() {
    try {
      return localStorage.getItem(TOUR_KEY) === '1';
    } catch {
      return true;
    }
  }

  function say(n, text) {
    step = n;
    data.tour = String(n);
    el.tour.textContent = text;
    el.tour.hidden = !text;
  }

  /** The visitor took over (or the tour ended): no more tour, now or on later visits. */
  function end() {
    clearTimeout(timer);
    if (step) {
      try {
        localStorage.setItem(TOUR_KEY, '1');
      } catch {
        /* no storage */
      }
    }
    say(0, '');
  }

  /** Set the controls to the tour's first game, if this visit gets a tour. */
  function maybeStart() {
    if (done()) return;
    el.mode.value = 'watch';
    el.speeds.value = 'superior-invader';
    el.goal.value = '2';
    el.input.value = '0';
    el.tier.value = '4';
    say(1, 'Guided watch, 1 of 2: an honest invader heads straight for its true goal G2. The defender reads its intent and catches it.');
  }

  /** A watched game reached its end. */
  function gameEnded() {
    if (step === 1) {
      timer = setTimeout(() => {
        el.input.value = '1';
        state.explicitMember = null;
        say(2, 'Guided watch, 2 of 2: the same game with an evolved deceptive invader. It pretends to go to G1 (dashed line); the defender believes it (purple ring) and is drawn away; then the invader turns to G2.');
        restart();
      }, BETWEEN_MS);
    } else if (step === 2) {
      end();
      el.tour.textContent = 'That was learned deception. Now pick any case and member, or switch the mode to play the invader yourself.';
      el.tour.hidden = false;
    }
  }

  return { maybeStart, gameEnded, end };
}
