// The live stream of a running campaign or trial (/api/live, Server-Sent Events): `trial` {id}
// when a trial starts, `frame` (a frame, newest wins) while it runs, `result` (its result line)
// when it ends; `status` (a live simulation's status, `graspsim live`) as it changes. EventSource
// reconnects by itself; the onStatus callback tells the header how the connection is.
import { api } from './api.js';

export class LiveStream {
  constructor({ onTrial, onFrame, onResult, onStatus, onState = null }) {
    this.source = new EventSource(api.liveUrl);
    const parse = (handler) => (e) => {
      let data;
      try {
        data = JSON.parse(e.data);
      } catch {
        return; // a malformed event is skipped; the next frame replaces it anyway
      }
      handler(data);
    };
    this.source.addEventListener('trial', parse(onTrial));
    this.source.addEventListener('frame', parse(onFrame));
    this.source.addEventListener('result', parse(onResult));
    if (onState) this.source.addEventListener('status', parse(onState));
    this.source.onopen = () => onStatus('connected');
    this.source.onerror = () => onStatus(this.source.readyState === EventSource.CLOSED ? 'closed' : 'reconnecting');
  }

  close() {
    this.source.close();
  }
}
