// The link's view-state keys (every key of the URL hash besides `v=`), as the core lists
// them (`KEYS` in src/viewstate.rs, `viewInfo().keys` from the wasm). A static copy for
// pages that load no wasm, such as an embedding host page; tests/view_keys.rs fails when
// it differs from the core's list.

export const VIEW_KEYS = Object.freeze([
  'learn',
  'mode',
  'speeds',
  'goal',
  'input',
  'member',
  'tier',
  'seed',
  'defender',
  'start',
  'front',
  'hide',
  'show',
]);
