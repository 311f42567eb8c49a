// The URL names the trial and time shown (#trial=…&t=…, t in seconds), so a view can be
// reloaded or shared. Reading it is done on boot and whenever the user edits the hash
// (hashchange); writing uses replaceState (no history entry per time step, no hashchange) at
// most every half second while playing.

// {trial: id or null, t: [s] or null} of a URL's hash (the page's by default).
export function readHash(hash = location.hash) {
  const p = new URLSearchParams(hash.slice(1));
  const t = Number(p.get('t'));
  return { trial: p.get('trial'), t: p.has('t') && p.get('t') !== '' && Number.isFinite(t) ? t : null };
}

export function writeHash(trial, t = null) {
  const time = t === null ? '' : `&t=${t.toFixed(3)}`;
  history.replaceState(null, '', `#trial=${encodeURIComponent(trial)}${time}`);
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
