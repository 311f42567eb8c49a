// The plan in 3D (the approach inspector's drawing; docs/approach-objective.md "Output" names the
// plan.json fields): the bounding volume (translucent, edged), one marker per verified candidate
// at its hand centre and touch height (green accepted, red collision, orange unreachable, black
// the chosen one), and for the selected candidate its finger closing paths at the touch height,
// the palm's descent, the contact points that rejected it (drawn through everything), and — for
// the chosen approach — the hand as planned at the descent start and at touch, with each
// fingertip's path over the closing poses.
//
// Memory: the materials and the marker sphere live as long as the page; everything else is
// disposed when the plan or the selection changes. Ghost hands share the scene bodies' geometry
// (never disposed here) and are dropped before those bodies are retired.
import * as THREE from 'three';
import { setWorldPose } from './geometry.js';

const STATUS_COLOURS = { accepted: 0x2e8b3e, collision: 0xd62828, unreachable: 0xe08a00, missed_boundary: 0x7b8190 };
const CHOSEN_COLOUR = 0x111111;
const FINGER_COLOURS = [0x1f77b4, 0xff7f0e, 0x2ca02c];
const MARKER_RADIUS = 0.0015; // [m]
const HIT_RADIUS = 0.003; // [m]

export class PlanLayer {
  constructor(scene) {
    this.group = new THREE.Group();
    this.group.name = 'plan';
    this.group.visible = false;
    scene.add(this.group);
    this.materials = makeMaterials();
    this.sphere = new THREE.SphereGeometry(1, 12, 8);
    this.plan = null;
    this.content = new THREE.Group(); // volume and markers of this plan
    this.selection = new THREE.Group(); // the selected candidate's paths, hits and ghosts
    this.group.add(this.content, this.selection);
    this.markers = null;
    this.handBodies = [];
  }

  // plan: plan.json (or null); candidates: the plan's verified candidates, best rank first.
  setPlan(plan, candidates) {
    this.clearSelection();
    disposeOwned(this.content);
    this.plan = plan;
    this.candidates = candidates;
    this.markers = null;
    if (!plan) return;
    const volume = volumeMeshes(plan.bounding_volume, this.materials);
    if (volume) this.content.add(...volume);
    if (candidates.length) this.content.add((this.markers = this.candidateMarkers(candidates)));
  }

  // The scene's hand bodies (Groups named like plan.json's pose bodies), for the ghost hands.
  setHandBodies(groups) {
    this.clearSelection();
    this.handBodies = groups;
  }

  candidateMarkers(candidates) {
    const mesh = new THREE.InstancedMesh(this.sphere, this.materials.marker, candidates.length);
    mesh.name = 'candidates';
    mesh.renderOrder = 2;
    const m = new THREE.Matrix4();
    const colour = new THREE.Color();
    const best = this.chosenCandidate();
    candidates.forEach((c, i) => {
      const chosen = c === best;
      const r = chosen ? 2 * MARKER_RADIUS : MARKER_RADIUS;
      m.makeScale(r, r, r).setPosition(c.x, c.y, c.h);
      mesh.setMatrixAt(i, m);
      mesh.setColorAt(i, colour.setHex(chosen ? CHOSEN_COLOUR : STATUS_COLOURS[c.status] ?? 0x999999));
    });
    mesh.userData.ranks = candidates.map((c) => c.rank);
    return mesh;
  }

  // The candidate the plan chose: the accepted one at plan.chosen's approach (the best-ranked
  // accepted one).
  chosenCandidate() {
    return chosenOf(this.plan, this.candidates);
  }

  show(on) {
    this.group.visible = on;
  }

  // The middle of the volume (its contour's vertex mean at half its height); null without one.
  centre() {
    const bv = this.plan?.bounding_volume;
    const ring = bv?.contour;
    if (!Array.isArray(ring) || !ring.length) return null;
    const mean = (k) => ring.reduce((sum, p) => sum + p[k], 0) / ring.length;
    return new THREE.Vector3(mean(0), mean(1), (bv.zmax ?? 0.1) / 2);
  }

  // Draws candidate `c` (an entry of `candidates`) as selected.
  select(c) {
    this.clearSelection();
    if (!c || !this.plan) return;
    const h = c.h;
    (c.fingers ?? []).forEach((f, i) => {
      if (!Array.isArray(f.open_point) || !Array.isArray(f.touch_point)) return;
      const colour = FINGER_COLOURS[i % 3];
      this.selection.add(line([[...f.open_point, h], [...f.touch_point, h]], this.materials.finger(colour)));
      this.selection.add(this.dot([...f.touch_point, h], MARKER_RADIUS * 1.5, this.materials.fingerDot(colour)));
    });
    const top = descentStart(this.plan, c);
    this.selection.add(line([[c.x, c.y, top], [c.x, c.y, c.z]], this.materials.descent));
    this.selection.add(this.dot([c.x, c.y, c.z], MARKER_RADIUS * 2, this.materials.descentDot));
    for (const hit of c.rejection?.hits ?? []) {
      if (Array.isArray(hit.point)) this.selection.add(this.dot(hit.point, HIT_RADIUS, this.materials.hit, 'hit'));
    }
    if (c === this.chosenCandidate()) this.addChosenPoses(this.plan.chosen?.poses ?? []);
  }

  dot(p, radius, material, name = '') {
    const mesh = new THREE.Mesh(this.sphere, material);
    mesh.name = name;
    mesh.scale.setScalar(radius);
    mesh.position.set(p[0], p[1], p[2]);
    mesh.renderOrder = 2;
    mesh.userData.sharedGeometry = true;
    return mesh;
  }

  // Ghost hands at the first pose (descent start) and the last (touch); each hand body whose
  // name says "distal" traced over every pose from the grasp height on.
  addChosenPoses(poses) {
    if (poses.length < 2) return;
    for (const pose of [poses[0], poses[poses.length - 1]]) this.selection.add(this.ghost(pose));
    const closing = poses.slice(1);
    for (const name of Object.keys(closing[0].bodies ?? {}).filter((n) => /distal/.test(n))) {
      const path = closing.map((p) => p.bodies[name]).filter(Array.isArray);
      if (path.length > 1) this.selection.add(line(path.map((q) => q.slice(0, 3)), this.materials.tipPath));
    }
  }

  ghost(pose) {
    const hand = new THREE.Group();
    hand.name = `ghost ${pose.label}`;
    hand.userData.ghost = true;
    for (const body of this.handBodies) {
      const q = pose.bodies?.[body.name];
      if (!q) continue;
      const copy = new THREE.Group();
      for (const mesh of body.children) {
        if (!mesh.isMesh) continue;
        const m = new THREE.Mesh(mesh.geometry, this.materials.ghost);
        m.position.copy(mesh.position);
        m.quaternion.copy(mesh.quaternion);
        m.userData.sharedGeometry = true;
        copy.add(m);
      }
      setWorldPose(copy, q);
      hand.add(copy);
    }
    return hand;
  }

  clearSelection() {
    disposeOwned(this.selection);
  }

  // What is drawn, for tests/web: every candidate marker's rank and position, the hit markers,
  // the ghost hands, the volume's vertex count.
  drawn() {
    const p = new THREE.Vector3();
    const m = new THREE.Matrix4();
    const markers = [];
    for (let i = 0; i < (this.markers?.count ?? 0); ++i) {
      this.markers.getMatrixAt(i, m);
      p.setFromMatrixPosition(m);
      markers.push({ rank: this.markers.userData.ranks[i], position: [p.x, p.y, p.z] });
    }
    const hits = [];
    const ghosts = [];
    this.selection.traverse((o) => {
      if (o.name === 'hit') hits.push(o.position.toArray());
      if (o.userData.ghost) ghosts.push(o.name);
    });
    const volume = this.content.getObjectByName('volume edges');
    return { visible: this.group.visible, markers, hits, ghosts, volumeEdgeVertices: volume?.geometry.attributes.position.count ?? 0 };
  }
}

export function chosenOf(plan, candidates) {
  const chosen = plan?.found ? plan.chosen : null;
  if (!chosen) return null;
  const accepted = candidates.filter((c) => c.status === 'accepted');
  const same = (c) => ['x', 'y', 'theta', 'phi', 'h'].every((k) => c[k] === chosen[k]);
  return accepted.find(same) ?? accepted[0] ?? null;
}

// [m] palm height where the descent starts: the fingertips descent_clearance above zmax (as the
// planner's descentStartHeight).
function descentStart(plan, c) {
  const clearance = plan.config?.descent_clearance ?? 0.05;
  return (plan.bounding_volume?.zmax ?? 0) + clearance + (c.z - c.h);
}

function makeMaterials() {
  const basic = (colour, extra = {}) => new THREE.LineBasicMaterial({ color: colour, depthTest: false, ...extra });
  const fingerLines = new Map();
  const fingerDots = new Map();
  return {
    volume: new THREE.MeshBasicMaterial({ color: 0x4682c8, transparent: true, opacity: 0.14, depthWrite: false, side: THREE.DoubleSide }),
    edges: basic(0x2a5d9f, { depthTest: true }),
    // Markers and the selection's paths are drawn through the object: the candidates' hand
    // centres and touch points lie inside or on it.
    marker: new THREE.MeshBasicMaterial({ color: 0xffffff, depthTest: false }),
    descent: basic(0x111111),
    descentDot: new THREE.MeshBasicMaterial({ color: 0x111111, depthTest: false }),
    hit: new THREE.MeshBasicMaterial({ color: 0xff1a1a, depthTest: false }),
    tipPath: basic(0x6a1b9a),
    ghost: new THREE.MeshStandardMaterial({ color: 0xf0a030, transparent: true, opacity: 0.45, depthWrite: false }),
    finger: (c) => fingerLines.get(c) ?? fingerLines.set(c, basic(c)).get(c),
    fingerDot: (c) => fingerDots.get(c) ?? fingerDots.set(c, new THREE.MeshBasicMaterial({ color: c, depthTest: false })).get(c),
  };
}

function line(points, material) {
  const g = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(p[0], p[1], p[2])));
  const l = new THREE.Line(g, material);
  l.renderOrder = 2;
  return l;
}

// The volume between its contour (z = 0) and its top (z = zmax): translucent sides and top, the
// two rings and every few vertical edges. Null without both vertex rings.
function volumeMeshes(bv, materials) {
  const bottom = bv?.contour;
  // A plan.json from before `top` existed: a prism's top is its contour.
  const top = bv?.top ?? (bv?.kind === 'prism' ? bottom : null);
  const zmax = bv?.zmax;
  if (!Array.isArray(bottom) || !Array.isArray(top) || top.length !== bottom.length || bottom.length < 3 || !Number.isFinite(zmax)) return null;
  const n = bottom.length;
  const at = (ring, i, z) => new THREE.Vector3(ring[i % n][0], ring[i % n][1], z);
  const sides = [];
  const edges = [];
  for (let i = 0; i < n; ++i) {
    const [a, b, c, d] = [at(bottom, i, 0), at(bottom, i + 1, 0), at(top, i + 1, zmax), at(top, i, zmax)];
    sides.push(a, b, c, a, c, d);
    edges.push(a, b, d, c);
  }
  for (let i = 0; i < n; i += Math.max(1, Math.round(n / 16))) edges.push(at(bottom, i, 0), at(top, i, zmax));
  const shape = new THREE.Shape(top.map((p) => new THREE.Vector2(p[0], p[1])));
  const cap = new THREE.ShapeGeometry(shape).translate(0, 0, zmax);
  const side = new THREE.Mesh(new THREE.BufferGeometry().setFromPoints(sides), materials.volume);
  const lid = new THREE.Mesh(cap, materials.volume);
  const outline = new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(edges), materials.edges);
  side.name = 'volume';
  outline.name = 'volume edges';
  for (const m of [side, lid]) m.renderOrder = 1; // after the opaque scene, before the hits
  return [side, lid, outline];
}

// Removes `group`'s children and disposes the geometry each owns (not shared ones, nor the
// long-lived materials); instanced meshes free their instance buffers.
function disposeOwned(group) {
  group.traverse((o) => {
    if (o === group) return;
    if (o.isInstancedMesh) o.dispose();
    else if (!o.userData.sharedGeometry) o.geometry?.dispose();
  });
  group.clear();
}
