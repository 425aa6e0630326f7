// Loaded first, as a classic script, so that it sees every error, including a module or
// wasm that fails to load before main.js runs. It keeps them in `window.__feint.errors`
// (read by the e2e harness, xtask/src/e2e/mod.rs) and shows them in the visible error box
// `#error` (index.html): a failure must never leave a silently blank canvas.
'use strict';
(function () {
  var errors = [];
  var pending = [];
  window.__feint = window.__feint || {};
  window.__feint.errors = errors;

  function box() {
    return document.getElementById('error');
  }

  function show(message) {
    var el = box();
    if (!el) {
      pending.push(message);
      return;
    }
    var p = document.createElement('p');
    p.textContent = message; // never innerHTML: messages can quote URLs and file contents
    el.appendChild(p);
    el.hidden = false;
  }

  function record(message, visible) {
    var text = String(message);
    errors.push(text);
    if (visible) show(text);
  }

  // main.js reports loading and start-up failures here with a sentence for the visitor.
  window.feintReportError = function (message) {
    record(message, true);
  };

  window.addEventListener(
    'error',
    function (e) {
      var t = e.target;
      if (t && t !== window && (t.src || t.href)) {
        // A <script> or <link> that failed to load (capture phase: such events do not bubble).
        record('Could not load ' + (t.src || t.href) + '. The page cannot start without it.', true);
      } else {
        record('Error: ' + (e.message || e.error || 'unknown') + (e.filename ? ' (' + e.filename + ':' + e.lineno + ')' : ''), true);
      }
    },
    true
  );
  window.addEventListener('unhandledrejection', function (e) {
    var r = e.reason;
    record('Unhandled error: ' + (r && r.message ? r.message : String(r)), true);
  });
  window.addEventListener('securitypolicyviolation', function (e) {
    record('Blocked by the Content-Security-Policy: ' + e.blockedURI + ' (' + e.violatedDirective + ')', true);
  });
  var consoleError = console.error;
  console.error = function () {
    var parts = [];
    for (var i = 0; i < arguments.length; i++) parts.push(String(arguments[i]));
    // A wasm panic arrives here (src/web/mod.rs installs a panic hook that calls console.error).
    record(parts.join(' '), true);
    return consoleError.apply(console, arguments);
  };
  document.addEventListener('DOMContentLoaded', function () {
    var waiting = pending;
    pending = [];
    waiting.forEach(show);
  });
})();
