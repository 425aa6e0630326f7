// Fills #by-mount in www/embed-demo.html through the embedding API (www/embed.js).
import { mount } from './embed.js';

mount(document.getElementById('by-mount'), {
  mode: 'watch',
  speeds: 'superior-invader',
  goal: 2,
  input: 1,
  tier: 'end',
  height: '700px',
});
