// The tactile pads as coloured cells on the hand in 3D: one instanced flat box per cell, in the
// pad frame, on the pad's flat or curved surface and turned to its normal there (pad-geometry.js,
// docs/http-api.md), lifted 0.4 mm off the pad so it does not flicker against the finger.
import * as THREE from 'three';
import { applyPose } from './geometry.js';
import { magnitudeColour, PRESSURE_MAX_PA, samePressures } from './colormap.js';
import { cellPlacements } from './pad-geometry.js';

const LIFT = 0.0004;
const CELL_COLOUR = new THREE.Color(); // scratch: show() runs every frame and keeps no colour

export class PadCells {
  constructor(pads, bodyGroups) {
    this.meshes = [];
    const colour = new THREE.Color();
    for (const pad of pads) {
      const body = bodyGroups[pad.body];
      const rows = pad.rows | 0;
      const cols = pad.cols | 0;
      if (!body || rows <= 0 || cols <= 0) {
        this.meshes.push(null);
        continue;
      }
      const [px, py] = pad.pitch ?? [0.0034, 0.0034];
      const cell = new THREE.BoxGeometry(px * 0.88, py * 0.88, 0.0003);
      const mesh = new THREE.InstancedMesh(cell, new THREE.MeshBasicMaterial(), rows * cols);
      const m = new THREE.Matrix4();
      const q = new THREE.Quaternion();
      const up = new THREE.Vector3(0, 0, 1);
      const n = new THREE.Vector3();
      const at = new THREE.Vector3();
      const one = new THREE.Vector3(1, 1, 1);
      cellPlacements(pad).forEach((cell, k) => {
        n.fromArray(cell.n);
        at.fromArray(cell.p).addScaledVector(n, LIFT);
        mesh.setMatrixAt(k, m.compose(at, q.setFromUnitVectors(up, n), one));
        mesh.setColorAt(k, colour.setRGB(0.27, 0.0, 0.33, THREE.SRGBColorSpace));
      });
      const frame = new THREE.Group();
      frame.name = `${pad.name}_cells`;
      applyPose(frame, pad.pose);
      frame.add(mesh);
      body.add(frame);
      mesh.userData = { rows, cols };
      this.meshes.push(mesh);
    }
  }

  // tactile: frame.tactile (per pad, Pa); visible: draw the cells at all. A pad whose pressures
  // are those it shows already is not recoloured (no colour buffer upload for it).
  show(tactile, visible) {
    this.meshes.forEach((mesh, k) => {
      if (!mesh) return;
      mesh.visible = !!visible;
      const cells = tactile?.[k];
      if (!visible || !Array.isArray(cells) || cells.length !== mesh.count) return;
      if (samePressures(mesh.userData.shown, cells)) return;
      mesh.userData.shown = cells;
      for (let i = 0; i < mesh.count; ++i) {
        const [r, g, b] = magnitudeColour(cells[i] / PRESSURE_MAX_PA);
        mesh.setColorAt(i, CELL_COLOUR.setRGB(r / 255, g / 255, b / 255, THREE.SRGBColorSpace));
      }
      mesh.instanceColor.needsUpdate = true;
    });
  }
}
