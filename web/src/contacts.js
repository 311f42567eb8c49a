// Contact points (small spheres) and contact forces (arrows) of one frame. The arrow is the force
// on the grasped object, drawn ending at the contact point (pushing into the object) so it stays
// visible outside the object; contacts between other bodies show the force on body b. Length:
// 1 cm per `forceScale` newtons. Objects are pooled: a frame only moves and recolours them. The
// pool's geometries and materials are shared and live as long as the viewer (three of each);
// reset() drops the pooled meshes when another trial opens, so one trial's many contacts do
// not stay allocated for the next.
import * as THREE from 'three';

const POINT_COLOUR = 0xffd21f;
const ARROW_COLOUR = 0xd62828; // as in report.png
const ARROW_ON_RED = 0x1b8fd6; // for a red object, on which red arrows vanish
const OTHER_COLOUR = 0x8a5a00;
const MIN_FORCE = 1e-3; // [N] below this no arrow

export class ContactLayer {
  constructor(scene) {
    this.group = new THREE.Group();
    this.group.name = 'contacts';
    scene.add(this.group);
    this.pointGeometry = new THREE.SphereGeometry(0.0025, 10, 6);
    this.pointMaterial = new THREE.MeshBasicMaterial({ color: POINT_COLOUR, depthTest: false });
    this.shaftGeometry = new THREE.CylinderGeometry(0.0012, 0.0012, 1, 8);
    this.headGeometry = new THREE.ConeGeometry(0.0035, 1, 12);
    this.arrowMaterial = new THREE.MeshBasicMaterial({ color: ARROW_COLOUR });
    this.otherMaterial = new THREE.MeshBasicMaterial({ color: OTHER_COLOUR });
    this.points = [];
    this.arrows = [];
  }

  // The object's [r, g, b] (0..1): arrows switch to blue when the object itself is reddish.
  setObjectColour(rgb) {
    const [r, g, b] = rgb ?? [0.5, 0.5, 0.5];
    const c = new THREE.Color().setRGB(r, g, b);
    const { h, s } = c.getHSL({});
    const reddish = s > 0.35 && (h < 0.06 || h > 0.94);
    this.arrowMaterial.color.setHex(reddish ? ARROW_ON_RED : ARROW_COLOUR);
  }

  clear() {
    for (const o of [...this.points, ...this.arrows]) o.visible = false;
  }

  reset() {
    this.group.clear();
    this.points = [];
    this.arrows = [];
  }

  // Meshes in the pool (visible or not).
  get pooled() {
    return this.points.length + this.arrows.length;
  }

  // contacts: frame.contacts; objectIndex: body index of the object (−1 unknown);
  // options: {contacts: bool, forces: bool, forceScale: N per cm}.
  show(contacts, objectIndex, { contacts: showPoints, forces: showForces, forceScale }) {
    let np = 0;
    let na = 0;
    const { f, p, ft, dir } = SCRATCH; // show() runs every frame: no vectors allocated per contact
    for (const c of contacts) {
      if (!Array.isArray(c.p) || c.p.length < 3) continue;
      p.fromArray(c.p);
      if (showPoints) this.point(np++).position.copy(p);
      if (!showForces || !Array.isArray(c.n)) continue;
      // Force on b: fn·n + ft (docs/recording-format.md); on a, the opposite.
      f.fromArray(c.n).multiplyScalar(c.fn ?? 0);
      if (Array.isArray(c.ft)) f.add(ft.fromArray(c.ft));
      const onObject = c.a === objectIndex || c.b === objectIndex;
      if (c.a === objectIndex) f.negate();
      const magnitude = f.length();
      if (magnitude < MIN_FORCE) continue;
      const length = (0.01 * magnitude) / (forceScale || 1);
      dir.copy(f).divideScalar(magnitude);
      this.arrow(na++).place(p, dir, length, onObject ? this.arrowMaterial : this.otherMaterial);
    }
    for (let i = np; i < this.points.length; ++i) this.points[i].visible = false;
    for (let i = na; i < this.arrows.length; ++i) this.arrows[i].visible = false;
  }

  point(i) {
    if (!this.points[i]) {
      const m = new THREE.Mesh(this.pointGeometry, this.pointMaterial);
      m.renderOrder = 2; // drawn over the surfaces it sits on
      this.points[i] = m;
      this.group.add(m);
    }
    this.points[i].visible = true;
    return this.points[i];
  }

  arrow(i) {
    if (!this.arrows[i]) {
      this.arrows[i] = new Arrow(this.shaftGeometry, this.headGeometry, this.arrowMaterial);
      this.group.add(this.arrows[i]);
    }
    this.arrows[i].visible = true;
    return this.arrows[i];
  }
}

// A solid arrow (WebGL lines are 1 px wide: too thin to read): unit shaft and head along +y,
// scaled per use; its tip is placed at the contact point.
class Arrow extends THREE.Group {
  constructor(shaftGeometry, headGeometry, material) {
    super();
    // Given a material: without one, three.js would make a throwaway material per mesh.
    this.shaft = new THREE.Mesh(shaftGeometry, material);
    this.head = new THREE.Mesh(headGeometry, material);
    this.add(this.shaft, this.head);
  }

  place(tip, dir, length, material) {
    const head = Math.min(0.008, length * 0.4);
    this.shaft.material = material;
    this.head.material = material;
    this.shaft.scale.set(1, length - head, 1);
    this.shaft.position.set(0, (length - head) / 2, 0);
    this.head.scale.set(1, head, 1);
    this.head.position.set(0, length - head / 2, 0);
    this.position.copy(tip).addScaledVector(dir, -length);
    this.quaternion.setFromUnitVectors(Y, dir);
  }
}

const Y = new THREE.Vector3(0, 1, 0);
const SCRATCH = { f: new THREE.Vector3(), p: new THREE.Vector3(), ft: new THREE.Vector3(), dir: new THREE.Vector3() };
