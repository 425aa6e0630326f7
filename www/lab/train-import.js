// Importing a feint-llp file into the Train panel (#tr-json, #tr-import-text,
// #tr-import-file), from `feint train-llp` or an earlier export. The core's loader checks
// it (WebRuleBase, src/web/files.rs); a good one is offered to Play and Evolve like a
// trained one (a 'feint:llp' event), a bad one's message is shown and nothing changes.
// On the panel's dataset: `imported`, the speeds of the last imported rule base;
// `importError` its message.

import { WebRuleBase } from '../pkg/feint.js';
import { $, errorText, showError as say } from '../lib/dom.js';
import { t as tr, num } from '../lib/i18n.js';

/** Wire the import controls; `el` holds #tr-json and #tr-status, `data` the panel's dataset. */
export function createImport(el, data) {
  const importError = $('tr-import-error');
  const importStatus = $('tr-import-status');
  function importSays(error, status) {
    say(importError, error);
    importStatus.hidden = !status;
    importStatus.textContent = status || '';
  }
  async function importRuleBase(text, source) {
    importSays('', '');
    delete data.importError;
    try {
      const rb = new WebRuleBase(text);
      const f = rb.info();
      rb.free();
      const label = tr('train.imported.label', { source, epochs: f.epochs, seed: f.seed, wi: num(f.wi), wd: num(f.wd) });
      window.dispatchEvent(new CustomEvent('feint:llp', { detail: { speeds: f.speeds, json: text, label } }));
      const said = tr('train.imported', { speeds: tr(`speeds.${f.speeds}`), label });
      el.status.textContent = said;
      importSays('', said);
      data.imported = f.speeds;
    } catch (e) {
      data.importError = errorText(e);
      importSays(tr('train.import.bad', { source, reason: errorText(e) }), '');
    }
  }
  $('tr-import-text').addEventListener('click', () => importRuleBase(el.json.value, tr('train.textBox')));
  const importFile = $('tr-import-file');
  importFile.addEventListener('change', async () => {
    const f = importFile.files && importFile.files[0];
    if (!f) return;
    let text;
    try {
      text = await f.text();
    } catch (e) {
      importSays(tr('train.readError', { name: f.name, reason: errorText(e) }), '');
      return;
    }
    el.json.value = text;
    importFile.value = '';
    await importRuleBase(text, f.name);
  });
}
