// ESLint's flat config for the page's JavaScript: everything under www/ (index.html has no
// inline script: its two scripts are www/errors.js and www/main.js, and the lint stage
// checks it stays so). `cargo xtask test --only lint-js` runs it with the ESLint that
// xtask/src/tools.rs pins (it installs no plugin and no preset, so this file imports
// nothing).
//
// The globals are the browser's and the workers' APIs the page uses, listed by name: a
// name not listed is a typo or a new API, and `no-undef` says which.

/** The web platform's globals the page's main thread uses (ECMAScript's come built in). */
const BROWSER = [
  'window',
  'document',
  'location',
  'history',
  'navigator',
  'localStorage',
  'performance',
  'console',
  'setTimeout',
  'clearTimeout',
  'setInterval',
  'clearInterval',
  'requestAnimationFrame',
  'cancelAnimationFrame',
  'queueMicrotask',
  'structuredClone',
  'fetch',
  'Response',
  'URL',
  'URLSearchParams',
  'Blob',
  'TextEncoder',
  'TextDecoder',
  'Event',
  'CustomEvent',
  'Worker',
  'IntersectionObserver',
  'ResizeObserver',
  'MutationObserver',
  'PerformanceObserver',
  'Element',
  'HTMLElement',
  'ImageData',
  'Option',
  'getComputedStyle',
  'matchMedia',
  'devicePixelRatio',
  'customElements',
  'DOMException',
  'AbortController',
];

/** What a module worker has besides ECMAScript's globals. */
const WORKER = ['self', 'postMessage', 'onmessage', 'console', 'performance', 'setTimeout', 'clearTimeout', 'fetch', 'URL', 'TextEncoder', 'TextDecoder', 'structuredClone'];

const globals = (names) => Object.fromEntries(names.map((n) => [n, 'readonly']));

/** The rules, all errors: a mistake the page would only show at run time, or dead code. */
const RULES = {
  'no-dupe-keys': 'error',
  'no-unused-vars': ['error', { args: 'after-used', caughtErrors: 'none', ignoreRestSiblings: true }],
  'no-undef': 'error',
  // Variables (and classes) are declared before any use, even from a callback, so a
  // read in the temporal dead zone cannot happen; functions are hoisted. Parts that call
  // each other (www/play/play.js) meet through one object filled once they all exist.
  'no-use-before-define': ['error', { functions: false, classes: true, variables: true }],
  'no-redeclare': 'error',
  'no-const-assign': 'error',
  'no-dupe-args': 'error',
  'no-dupe-class-members': 'error',
  'no-dupe-else-if': 'error',
  'no-duplicate-case': 'error',
  'no-duplicate-imports': 'error',
  'no-func-assign': 'error',
  'no-import-assign': 'error',
  'no-self-assign': 'error',
  'no-self-compare': 'error',
  'no-unreachable': 'error',
  'no-unsafe-finally': 'error',
  'no-unsafe-negation': 'error',
  'no-unused-private-class-members': 'error',
  'no-unused-labels': 'error',
  'use-isnan': 'error',
  'valid-typeof': 'error',
  'no-shadow-restricted-names': 'error',
  'no-empty-pattern': 'error',
  'no-constant-binary-expression': 'error',
  'no-loss-of-precision': 'error',
  'getter-return': 'error',
  'constructor-super': 'error',
  'no-this-before-super': 'error',
  'no-class-assign': 'error',
  'no-setter-return': 'error',
  'no-sparse-arrays': 'error',
  'no-invalid-regexp': 'error',
};

export default [
  { ignores: ['www/pkg/**'] },
  {
    files: ['www/**/*.js'],
    languageOptions: { ecmaVersion: 2024, sourceType: 'module', globals: globals(BROWSER) },
    linterOptions: { reportUnusedDisableDirectives: 'error' },
    rules: RULES,
  },
  // The one classic script: it runs before the modules, to catch their load errors.
  { files: ['www/errors.js'], languageOptions: { sourceType: 'script' } },
  // Module workers: the pool's and the coordinator's, Train's, the held-out judgement's.
  { files: ['www/**/*worker.js', 'www/**/coordinator.js'], languageOptions: { globals: globals(WORKER) } },
];
