// A click-to-run embed's poster (www/embed/mount.js): shown instead of the iframe until
// its Play button is pressed, so that a page of many embeds loads none of them.

/**
 * A click-to-run embed's poster: the title, the view it will show, and a Play button.
 * Built from DOM nodes and text only (no markup from values), styled through the style
 * properties (which a host CSP without 'unsafe-inline' still allows).
 */
export function makePoster(options, view, run, defaultTitle) {
  const node = document.createElement('div');
  node.className = 'feint-embed-poster';
  node.setAttribute('role', 'group');
  node.setAttribute('aria-label', defaultTitle);
  Object.assign(node.style, {
    boxSizing: 'border-box',
    width: options.width === undefined ? '100%' : String(options.width),
    maxWidth: '100%',
    minHeight: options.height === undefined ? '240px' : String(options.height),
    display: 'flex',
    flexDirection: 'column',
    alignItems: 'center',
    justifyContent: 'center',
    gap: '0.75em',
    padding: '1.5em',
    background: '#0f1720',
    color: '#e6edf3',
    borderRadius: '6px',
    font: '16px/1.4 system-ui, sans-serif',
    textAlign: 'center',
  });
  const title = document.createElement('strong');
  title.textContent = options.title === undefined ? defaultTitle : String(options.title);
  const what = document.createElement('span');
  what.className = 'feint-embed-view';
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'feint-embed-run';
  button.textContent = '▶ Play';
  Object.assign(button.style, { font: 'inherit', padding: '0.5em 1.4em', borderRadius: '4px', border: '0', background: '#e69f00', color: '#000', cursor: 'pointer' });
  button.addEventListener('click', () => run());
  node.append(title, what, button);
  const describe = () => {
    const parts = [];
    if (view.learn && view.learn !== '0' && view.learn !== 'sandbox') parts.push(`chapter ${view.learn}`);
    else {
      parts.push(view.mode || 'watch');
      if (view.speeds) parts.push(`${view.speeds} speeds`);
      if (view.goal) parts.push(`goal ${view.goal}`);
      if (view.input) parts.push(`input set ${view.input}`);
    }
    what.textContent = `${parts.join(' · ')}. Runs in your browser once you press Play.`;
  };
  describe();
  return { node, describe };
}
