// The URL names the trial and time shown (#trial=…&t=…, t in seconds), and with two engines side
// by side the engines of the left and right view (#trial=…&engines=ode,mujoco&t=…), so a view can
// be reloaded or shared. Reading it is done on boot and whenever the user edits the hash
// (hashchange); writing uses replaceState (no history entry per time step, no hashchange) at
// most every half second while playing.

// {trial: id or null, t: [s] or null, engines: [left, right] or null} of a URL's hash (the page's
// by default). engines is null unless it names two different engines.
export function readHash(hash = location.hash) {
  const p = new URLSearchParams(hash.slice(1));
  const t = Number(p.get('t'));
  const engines = (p.get('engines') ?? '').split(',').filter(Boolean);
  return {
    trial: p.get('trial'),
    t: p.has('t') && p.get('t') !== '' && Number.isFinite(t) ? t : null,
    engines: engines.length === 2 && engines[0] !== engines[1] ? engines : null,
  };
}

// engines: [left, right] while two engines are shown side by side, else null.
export function writeHash(trial, t = null, engines = null) {
  const pair = engines ? `&engines=${engines.map(encodeURIComponent).join(',')}` : '';
  const time = t === null ? '' : `&t=${t.toFixed(3)}`;
  history.replaceState(null, '', `#trial=${encodeURIComponent(trial)}${pair}${time}`);
}

// Calls write() at most once per `ms` while remember() keeps being called.
export function throttled(write, ms = 500) {
  let timer = null;
  return () => {
    if (timer) return;
    timer = setTimeout(() => {
      timer = null;
      write();
    }, ms);
  };
}
