// The scene's range and switch sensors at the time shown (docs/recording-format.md, "Sensor
// samples"; each frame carries the samples read since the previous one, so the newest sample of
// each sensor is looked up backwards from the frame shown): the 3D scanner's point cloud, the
// line scanner's fan of rays to their hits, the 1D range sensor's ray to its hit (or out to its
// maximum range, grey, when nothing is within range) and each switch as a marker, green while
// on, grey while off. One object per sensor, built when the scene is set and only moved and
// refilled per frame.
import * as THREE from 'three';

const SCAN_COLOUR = 0x1f77b4;
const LINE_COLOUR = 0x9467bd;
const RANGE_HIT = 0x17becf;
const NO_HIT = 0x9a9a9a;
const SWITCH_ON = 0x2ca02c;
const SWITCH_OFF = 0x8c8c8c;
const LOOK_BACK = 2000; // frames searched backwards for a sensor's newest sample

// Per sensor (scene order) the newest sample in frames[0..index], null where none.
export function newestSamples(frames, index, count) {
  const out = new Array(count).fill(null);
  let missing = count;
  for (let i = index; i >= 0 && i > index - LOOK_BACK && missing > 0; --i) {
    const samples = frames[i].sensors ?? [];
    for (let k = samples.length - 1; k >= 0; --k) { // a frame's samples are oldest first
      const s = samples[k];
      if (s.sensor >= 0 && s.sensor < count && !out[s.sensor]) {
        out[s.sensor] = s;
        missing -= 1;
      }
    }
  }
  return out;
}

// View options with each sensor's newest sample at time t from a FrameStore (frames carry only
// the samples read since the previous frame), for SceneView.showFrame.
export function withSensorSamples(options, store, t, count) {
  if (!count || !options.sensors) return options;
  return { ...options, sensorSamples: newestSamples(store.frames, store.indexAt(t), count) };
}

export class SensorLayer {
  constructor(scene) {
    this.group = new THREE.Group();
    this.group.name = 'sensors';
    scene.add(this.group);
    this.views = [];
  }

  // Builds one view per sensor of the scene (/scene's `sensors`, the recording header's).
  setSensors(sensors) {
    this.reset();
    this.views = (sensors ?? []).map((s) => makeView(s));
    for (const v of this.views) if (v.object) this.group.add(v.object);
  }

  reset() {
    for (const v of this.views) disposeView(v);
    this.group.clear();
    this.views = [];
  }

  // samples: per sensor its newest sample (or null); visible: the sensors toggle.
  show(samples, visible) {
    this.group.visible = visible;
    if (!visible) return;
    this.views.forEach((v, i) => v.update(samples?.[i] ?? null));
  }

  // What is drawn, for tests: per sensor {name, kind, t, points, rays, length, on, colour}.
  describe() {
    return this.views.map((v) => ({ name: v.name, kind: v.kind, visible: this.group.visible && !!v.object?.visible, ...v.drawn }));
  }
}

function makeView(sensor) {
  const build = { scanner3d: scanView, line_scanner: lineView, range1d: rangeView, switch: switchView }[sensor.kind];
  const view = build ? build(sensor) : { object: null, update() {} };
  return Object.assign(view, { name: sensor.name, kind: sensor.kind, drawn: view.drawn ?? {} });
}

function disposeView(v) {
  v.object?.traverse((o) => {
    o.geometry?.dispose();
    o.material?.dispose();
  });
}

// The sample's pose [x, y, z, qw, qx, qy, qz] onto an object.
function place(object, pose) {
  object.position.set(pose[0], pose[1], pose[2]);
  object.quaternion.set(pose[4], pose[5], pose[6], pose[3]);
}

function positions(n) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(Math.max(1, n) * 3), 3));
  g.setDrawRange(0, 0);
  return g;
}

// The point cloud, in the world (its samples are world points).
function scanView(sensor) {
  const geometry = positions((sensor.width ?? 1) * (sensor.height ?? 1));
  const object = new THREE.Points(geometry, new THREE.PointsMaterial({ color: SCAN_COLOUR, size: 0.006 }));
  object.frustumCulled = false;
  const view = { object, drawn: { t: null, points: 0 } };
  view.update = (s) => {
    object.visible = !!s;
    if (!s) return;
    const p = s.points ?? [];
    const n = Math.min(Math.floor(p.length / 3), geometry.attributes.position.count);
    geometry.attributes.position.array.set(p.length > n * 3 ? p.slice(0, n * 3) : p);
    geometry.attributes.position.needsUpdate = true;
    geometry.setDrawRange(0, n);
    view.drawn = { t: s.t, points: n };
  };
  return view;
}

// The fan: a segment from the sensor to each ray's hit (rays without one are not drawn).
function lineView(sensor) {
  const rays = sensor.rays ?? 1;
  const geometry = positions(2 * rays);
  const object = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: LINE_COLOUR }));
  object.frustumCulled = false;
  const view = { object, drawn: { t: null, rays: 0 } };
  view.update = (s) => {
    object.visible = !!s;
    if (!s) return;
    place(object, s.pose);
    const a = geometry.attributes.position.array;
    let n = 0;
    (s.ranges ?? []).forEach((r, i) => {
      if (r === null || !Number.isFinite(r)) return;
      const angle = rays === 1 ? 0 : -sensor.fov / 2 + (sensor.fov * i) / (rays - 1);
      a.set([0, 0, 0, r * Math.sin(angle), 0, r * Math.cos(angle)], 6 * n++);
    });
    geometry.attributes.position.needsUpdate = true;
    geometry.setDrawRange(0, 2 * n);
    view.drawn = { t: s.t, rays: n };
  };
  return view;
}

// The ray along the sensor's +z to its hit, or to max_range in grey without one.
function rangeView(sensor) {
  const geometry = positions(2);
  const material = new THREE.LineBasicMaterial({ color: RANGE_HIT });
  const object = new THREE.Line(geometry, material);
  object.frustumCulled = false;
  const view = { object, drawn: { t: null, length: null, hit: false } };
  view.update = (s) => {
    object.visible = !!s;
    if (!s) return;
    place(object, s.pose);
    const hit = s.range !== null && Number.isFinite(s.range);
    const length = hit ? s.range : sensor.max_range;
    geometry.attributes.position.array.set([0, 0, 0, 0, 0, length]);
    geometry.attributes.position.needsUpdate = true;
    geometry.setDrawRange(0, 2);
    material.color.setHex(hit ? RANGE_HIT : NO_HIT);
    view.drawn = { t: s.t, length, hit };
  };
  return view;
}

// A small sphere at the switch, coloured by its state.
function switchView() {
  const material = new THREE.MeshBasicMaterial({ color: SWITCH_OFF, depthTest: false });
  const object = new THREE.Mesh(new THREE.SphereGeometry(0.005, 12, 8), material);
  object.renderOrder = 3; // over the link it sits in
  const view = { object, drawn: { t: null, on: null, colour: null } };
  view.update = (s) => {
    object.visible = !!s;
    if (!s) return;
    place(object, s.pose);
    material.color.setHex(s.on ? SWITCH_ON : SWITCH_OFF);
    view.drawn = { t: s.t, on: !!s.on, colour: `#${material.color.getHexString()}` };
  };
  return view;
}
