// The Train panel's settings form (#tr-speeds, #tr-epochs, #tr-seed, #tr-wi, #tr-wd,
// #tr-every): read and checked before a run starts; a bad value is a sentence saying
// which field and what it accepts.

/**
 * The run's settings {speeds, epochs, seed, wi, wd, every} from the form `el`; throws an
 * Error naming the field when a value is not usable.
 */
export function readTrainForm(el) {
  const epochs = Number(el.epochs.value);
  if (!Number.isInteger(epochs) || epochs < 1 || epochs > 1_000_000) throw new Error('Epochs must be a whole number from 1 to 1,000,000.');
  const seed = el.seed.value.trim();
  if (!/^\d{1,20}$/.test(seed)) throw new Error('Seed must be a whole number (0 or more).');
  const weight = (input, name) => {
    const v = Number(input.value);
    if (input.value.trim() === '' || !(v >= 0 && v <= 1)) throw new Error(`${name} must be from 0 to 1.`);
    return v;
  };
  const everyText = el.every.value.trim();
  const every = everyText === '' ? Math.ceil(epochs / 20) : Number(everyText);
  if (!Number.isInteger(every) || every < 1) throw new Error('The capture test interval must be a whole number of epochs (1 or more), or empty for every 5 % of the run.');
  return { speeds: el.speeds.value, epochs, seed, wi: weight(el.wi, 'W_I'), wd: weight(el.wd, 'W_D'), every };
}
