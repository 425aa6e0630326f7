// The page's one namespace for what the e2e tests and `cargo xtask bench-web` read,
// `window.__feint` (www/errors.js creates it first, with `errors`):
//   errors            every error the page recorded (www/errors.js)
//   trajectory()      the watched game's rows, flat numbers (www/play/play.js)
//   posterior()       the game's posteriors so far, flat (3 per row; [] if none)
//   rules()           the rules overlay's data at the instant drawn (www/play/overlays.js)
//   heldOut()         #pl-heldout's judgements (www/play/heldout.js)
//   evolveSaves       the Evolve panel's checkpoint writes (www/lab/saved.js)
//   evolveSlowest     the slowest handling of each coordinator message type, ms
//   evolveProfile     where the last finished run's time went (www/lab/coordinator.js)

export const hooks = (window.__feint = window.__feint || {});
