// The live control's inputs (`graspsim live`, docs/http-api.md "Live control"), in one table each:
// the keys (shown on the page from this table) and the gamepad's sticks and buttons (the Gamepad
// API's standard mapping), both turned into the same commands.

const STEP = 0.01; // [m] one key press moves the palm this far (shift: five times)
const TURN = 0.1; // [rad] one press of q / e turns it this much
const PRESHAPES = [0, Math.PI / 3, Math.PI / 2]; // [rad] knuckle: parallel, three fingers spread, 90°

// key (KeyboardEvent.key, lower case) -> [what it does, command(shift)]
export const KEYS = [
  ['w', 'palm +x', (k) => ({ cmd: 'move', dx: STEP * k })],
  ['s', 'palm −x', (k) => ({ cmd: 'move', dx: -STEP * k })],
  ['a', 'palm +y', (k) => ({ cmd: 'move', dy: STEP * k })],
  ['d', 'palm −y', (k) => ({ cmd: 'move', dy: -STEP * k })],
  ['r', 'palm up', (k) => ({ cmd: 'move', dz: STEP * k })],
  ['f', 'palm down', (k) => ({ cmd: 'move', dz: -STEP * k })],
  ['q', 'turn left', (k) => ({ cmd: 'move', dyaw: TURN * k })],
  ['e', 'turn right', (k) => ({ cmd: 'move', dyaw: -TURN * k })],
  ['1', 'pre-shape parallel (0°)', () => ({ cmd: 'preshape', phi: PRESHAPES[0] })],
  ['2', 'pre-shape spread (60°)', () => ({ cmd: 'preshape', phi: PRESHAPES[1] })],
  ['3', 'pre-shape 90°', () => ({ cmd: 'preshape', phi: PRESHAPES[2] })],
  ['c', 'close (no tactile data)', () => ({ cmd: 'close' })],
  ['t', 'tactile controller on / off', (k, state) => ({ cmd: 'tactile', on: state.controller?.kind !== 'tactile' })],
  ['o', 'open', () => ({ cmd: 'open' })],
  ['l', 'lift 10 cm', () => ({ cmd: 'lift' })],
  [' ', 'record start / stop', (k, state) => ({ cmd: 'record', on: !state.recording })],
  ['backspace', 'reset', () => ({ cmd: 'reset' })],
];

const keyName = (key) => (key === ' ' ? 'space' : key);

// The legend: one row per key.
export function keyLegend(table) {
  table.replaceChildren(...KEYS.map(([key, what]) => {
    const row = document.createElement('tr');
    const k = document.createElement('td');
    k.innerHTML = `<kbd>${keyName(key)}</kbd>`;
    const w = document.createElement('td');
    w.textContent = what;
    row.append(k, w);
    return row;
  }));
}

// The command for a key event (null: not ours). `state`: the simulation's last status.
export function commandForKey(event, state) {
  const entry = KEYS.find(([key]) => key === event.key.toLowerCase());
  return entry ? entry[2](event.shiftKey ? 5 : 1, state ?? {}) : null;
}

// Gamepad (standard mapping): left stick moves the palm in x / y, right stick up / down and turns,
// buttons A close, B open, X tactile on / off, Y lift, shoulders the pre-shapes, back reset,
// start record.
export const GAMEPAD = {
  deadzone: 0.15,
  speed: 0.1, // [m/s] full stick deflection
  turnSpeed: 0.5, // [rad/s]
  period: 100, // [ms] between two stick moves (10 commands per second, well under the rate limit)
  buttons: [
    [0, 'A: close', () => ({ cmd: 'close' })],
    [1, 'B: open', () => ({ cmd: 'open' })],
    [2, 'X: tactile controller on / off', (state) => ({ cmd: 'tactile', on: state.controller?.kind !== 'tactile' })],
    [3, 'Y: lift', () => ({ cmd: 'lift' })],
    [4, 'LB: pre-shape parallel', () => ({ cmd: 'preshape', phi: PRESHAPES[0] })],
    [5, 'RB: pre-shape spread', () => ({ cmd: 'preshape', phi: PRESHAPES[1] })],
    [8, 'back: reset', () => ({ cmd: 'reset' })],
    [9, 'start: record start / stop', (state) => ({ cmd: 'record', on: !state.recording })],
  ],
};

const dead = (v) => (Math.abs(v) < GAMEPAD.deadzone ? 0 : v);

// The move the sticks ask for over one period, or null when they rest. axes: [lx, ly, rx, ry].
export function stickMove(axes) {
  const [lx, ly, rx, ry] = [0, 1, 2, 3].map((i) => dead(axes[i] ?? 0));
  if (!lx && !ly && !rx && !ry) return null;
  const s = (GAMEPAD.speed * GAMEPAD.period) / 1000;
  const turn = (GAMEPAD.turnSpeed * GAMEPAD.period) / 1000;
  // Stick up is negative on the standard mapping: up moves +x (away), and up on the right stick raises the palm.
  return { cmd: 'move', dx: -ly * s, dy: -lx * s, dz: -ry * s, dyaw: -rx * turn };
}
