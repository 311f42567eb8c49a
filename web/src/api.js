// The viewer's only door to the server (docs/http-api.md). Every call resolves to parsed JSON or
// throws an Error whose message is the server's {"error": …} text, so panels can show it.

export class ApiError extends Error {
  constructor(status, message) {
    super(message);
    this.status = status;
  }
}

// signal: an AbortSignal; an aborted request rejects with the browser's AbortError as it is.
async function getJson(path, signal = undefined) {
  let response;
  try {
    response = await fetch(path, { headers: { Accept: 'application/json' }, signal });
  } catch (e) {
    if (e.name === 'AbortError') throw e;
    throw new ApiError(0, `server unreachable (${path}): ${e.message}`);
  }
  const text = await response.text();
  let body = null;
  try {
    body = text ? JSON.parse(text) : null;
  } catch {
    throw new ApiError(response.status, `${path}: answer is not JSON (HTTP ${response.status})`);
  }
  if (!response.ok) {
    const reason = body && typeof body.error === 'string' ? body.error : `HTTP ${response.status}`;
    throw new ApiError(response.status, `${path}: ${reason}`);
  }
  return body;
}

const trialPath = (id) => `api/trials/${encodeURIComponent(id)}`;

export const api = {
  campaign: () => getJson('api/campaign'),
  trials: () => getJson('api/trials'),
  trial: (id) => getJson(trialPath(id)),
  scene: (id) => getJson(`${trialPath(id)}/scene`),
  // from/to in seconds (inclusive), stride ≥ 1; the server answers at most 2000 frames.
  frames: (id, from, to, stride = 1, signal = undefined) =>
    getJson(`${trialPath(id)}/frames?from=${from}&to=${to}&stride=${stride}`, signal),
  imageUrl: (id, name) => `${trialPath(id)}/${name}`,
  liveUrl: 'api/live',
};
