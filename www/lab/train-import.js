// Importing a feint-llp file into the Train panel (#tr-json, #tr-import-text,
// #tr-import-file), from `feint train-llp` or an earlier export. The core's loader checks
// it (WebRuleBase, src/web/files.rs); a good one is offered to Play and Evolve like a
// trained one (a 'feint:llp' event), a bad one's message is shown and nothing changes.
// On the panel's dataset: `imported`, the speeds of the last imported rule base;
// `importError` its message.

import { WebRuleBase } from '../pkg/feint.js';
import { $, errorText, showError as say } from '../lib/dom.js';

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
      const label = `imported from ${source}: ${f.epochs} epochs, seed ${f.seed}, W_I ${f.wi}, W_D ${f.wd}`;
      window.dispatchEvent(new CustomEvent('feint:llp', { detail: { speeds: f.speeds, json: text, label } }));
      const said = `The ${f.speeds} rule base (${label}) is now used in Play and Evolve.`;
      el.status.textContent = said;
      importSays('', said);
      data.imported = f.speeds;
    } catch (e) {
      data.importError = errorText(e);
      importSays(`Not imported: the rule base in ${source} is not usable. ${errorText(e)}`, '');
    }
  }
  $('tr-import-text').addEventListener('click', () => importRuleBase(el.json.value, 'the text box'));
  const importFile = $('tr-import-file');
  importFile.addEventListener('change', async () => {
    const f = importFile.files && importFile.files[0];
    if (!f) return;
    let text;
    try {
      text = await f.text();
    } catch (e) {
      importSays(`Could not read ${f.name}: ${errorText(e)}`, '');
      return;
    }
    el.json.value = text;
    importFile.value = '';
    await importRuleBase(text, f.name);
  });
}
