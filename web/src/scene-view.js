// The 3D view: a three.js scene built once per trial from /scene, then posed from frames. z is up
// (graspsim's world). Draws on demand (a changed frame, an orbit move, a resize), not in a loop,
// so an idle viewer costs nothing. A replaced scene is disposed (geometries, materials, instance
// buffers), so opening trial after trial does not grow GPU or JS memory: right after the new
// scene is first drawn, so the shader programs both use are kept instead of being deleted and
// compiled again (a few hundred ms on a software renderer).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { buildBodies, disposeTree, setWorldPose } from './geometry.js';
import { ContactLayer } from './contacts.js';
import { PadCells } from './pad-cells.js';
import { PlanLayer } from './plan-layer.js';
import { SensorLayer, newestSamples } from './sensor-layer.js';

export class SceneView {
  // sharedCamera: another SceneView whose camera (and orbit target) this one uses, so both show
  // the same viewpoint (two engines side by side); an orbit in either redraws both.
  constructor(container, { canvasId = 'view3d-canvas', sharedCamera = null } = {}) {
    this.container = container;
    // preserveDrawingBuffer: the canvas keeps its last image, so screenshots and pixel reads
    // (tests, "save image as") see what the user sees.
    // A software rasteriser (SwiftShader, llvmpipe: no GPU) draws every pixel on the CPU:
    // there the view has no multisampling and no shadows (each halves the frame rate) and is
    // drawn at half resolution while playing (setPlaying).
    this.software = isSoftwareWebGL();
    this.renderer = new THREE.WebGLRenderer({ antialias: !this.software, preserveDrawingBuffer: true });
    this.fullPixelRatio = Math.min(window.devicePixelRatio || 1, 2);
    this.renderer.setPixelRatio(this.fullPixelRatio);
    this.renderer.shadowMap.enabled = !this.software;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer.domElement.id = canvasId;
    container.append(this.renderer.domElement);
    this.makeCamera(sharedCamera);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xdfe3e8);
    this.addLights();
    this.bodies = [];
    this.root = new THREE.Group();
    this.scene.add(this.root);
    this.contacts = new ContactLayer(this.scene);
    this.planLayer = new PlanLayer(this.scene);
    this.sensorLayer = new SensorLayer(this.scene);
    this.padCells = null;
    this.objectIndex = -1;
    this.spent = { frames: 0, renderMs: 0, poseMs: 0 }; // see timing()
    this.retired = []; // the last scene's body groups, disposed once the next scene is drawn

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
  }

  // Its own camera, or the shared one's camera and orbit target (then the shared view frames it).
  makeCamera(shared) {
    this.camera = shared?.camera ?? new THREE.PerspectiveCamera(40, 1, 0.01, 50);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.requestRender());
    this.ownsCamera = !shared;
    if (!shared) return;
    this.controls.target = shared.controls.target;
    const redrawShared = () => shared.requestRender();
    const redrawThis = () => this.requestRender();
    this.controls.addEventListener('change', redrawShared);
    shared.controls.addEventListener('change', redrawThis);
    this.unshare = () => shared.controls.removeEventListener('change', redrawThis);
  }

  // Frees everything this view holds (its bodies, contact pool, plan layer, the WebGL context)
  // and takes its canvas off the page; the view is unusable afterwards.
  destroy() {
    this.destroyed = true;
    this.unshare?.();
    this.resizeObserver.disconnect();
    this.controls.dispose();
    this.clear();
    this.sensorLayer.reset();
    this.scene.traverse((o) => o.isLight && o.dispose?.());
    disposeTree(this.scene);
    // Held outside the scene graph while the pool or the plan is empty.
    for (const g of [this.contacts.pointGeometry, this.contacts.shaftGeometry, this.contacts.headGeometry, this.planLayer.sphere]) g.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss();
    this.renderer.domElement.remove();
  }

  addLights() {
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f96, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(0.8, -0.6, 2.0);
    sun.castShadow = true;
    sun.shadow.mapSize.set(1024, 1024);
    Object.assign(sun.shadow.camera, { left: -1, right: 1, top: 1, bottom: -1, near: 0.1, far: 5 });
    sun.shadow.bias = -0.0005;
    this.scene.add(sun);
  }

  // Replaces the scene. objectName picks the body the camera looks at and whose contact forces
  // are drawn (the grasped object); returns names of geoms that could not be drawn.
  setScene(scene, objectName) {
    this.retireBodies();
    const { groups, unknown } = buildBodies(scene);
    this.bodies = groups;
    for (const g of groups) this.root.add(g);
    this.objectIndex = findObject(scene.bodies ?? [], objectName);
    this.contacts.setObjectColour(scene.bodies?.[this.objectIndex]?.geoms?.[0]?.color);
    this.padCells = new PadCells(scene.pads ?? [], groups);
    this.sensorLayer.setSensors(scene.sensors ?? []);
    this.carried = null;
    this.framed = false;
    this.fadeRobot(this.robotFaded);
    this.root.visible = false; // bodies sit at the origin until the first frame poses them
    this.requestRender();
    return unknown;
  }

  // The plan is inspected (on) or not: the robot is faded, and the camera turns to the volume,
  // close enough to see the candidates and the planned hand above it.
  // Hiding the plan again restores the camera as it was.
  inspectPlan(on) {
    this.fadeRobot(on);
    const centre = on ? this.planLayer.centre() : null;
    if (on && centre) {
      this.cameraBeforePlan = { target: this.controls.target.clone(), position: this.camera.position.clone() };
      this.aim(centre, centre.clone().add(new THREE.Vector3(0.2, -0.17, 0.24)));
    } else if (!on && this.cameraBeforePlan) {
      this.aim(this.cameraBeforePlan.target, this.cameraBeforePlan.position);
      this.cameraBeforePlan = null;
    }
  }

  aim(target, position) {
    this.controls.target.copy(target);
    this.camera.position.copy(position);
    this.controls.update();
    this.requestRender();
  }

  // Draws the robot (SDH and LWA3 links) see-through while the plan is inspected, so the planned
  // hand and the volume are not hidden behind the recorded one; off restores their materials.
  fadeRobot(on) {
    this.robotFaded = on;
    for (const g of this.bodies) {
      if (!/^(sdh|lwa3)_/.test(g.name)) continue;
      g.traverse((o) => {
        if (!o.isMesh) return;
        const m = o.material;
        m.userData.opaque ??= { transparent: m.transparent, opacity: m.opacity, depthWrite: m.depthWrite };
        Object.assign(m, on ? { transparent: true, opacity: 0.08, depthWrite: false } : m.userData.opaque);
        m.needsUpdate = true;
      });
      g.traverse((o) => o.isMesh && (o.castShadow = !on));
    }
    this.requestRender();
  }

  clear() {
    this.retireBodies();
    this.disposeRetired();
    this.requestRender();
  }

  // Takes the bodies (with their pad cells) out of the scene and drops the contact pool; the
  // bodies wait in `retired` for disposeRetired(). Bodies retired earlier and never replaced by a
  // drawn scene are disposed now.
  retireBodies() {
    this.planLayer.setHandBodies([]); // its ghost hands share the retiring bodies' geometry
    this.disposeRetired();
    this.retired = [...this.root.children];
    this.root.clear();
    this.bodies = [];
    this.padCells = null;
    this.contacts.reset();
    this.sensorLayer.reset();
  }

  disposeRetired() {
    for (const group of this.retired) disposeTree(group);
    this.retired = [];
  }

  // What the renderer holds, for the memory check in tests/web (renderer.info.memory counts
  // geometries and textures uploaded to the GPU and not yet disposed).
  stats() {
    const { geometries, textures } = this.renderer.info.memory;
    let objects = 0;
    this.scene.traverse(() => ++objects);
    return { geometries, textures, programs: this.renderer.info.programs?.length ?? 0, objects, contactPool: this.contacts.pooled };
  }

  // Sensors of the scene shown (the recording's sampled sensors).
  get sensorCount() {
    return this.sensorLayer.views.length;
  }

  // Poses every body from a frame; the first posed frame also aims the camera at the object.
  // options.sensorSamples: each sensor's newest sample at the frame (default: the frame's own, and
  // for a sensor the frame has none of, the last one shown: the live page's stream has no store);
  // options.sensors: whether sensors are drawn (default true).
  showFrame(frame, options) {
    if (!frame) return;
    const t0 = performance.now();
    const poses = frame.poses ?? [];
    this.bodies.forEach((g, i) => setWorldPose(g, poses[i]));
    this.root.visible = true;
    this.contacts.show(frame.contacts ?? [], this.objectIndex, options);
    this.padCells?.show(frame.tactile, options.pads);
    const samples = options.sensorSamples ?? this.carrySamples(frame);
    this.sensorLayer.show(samples, options.sensors !== false);
    if (!this.framed && this.ownsCamera) this.frameCamera(poses[this.objectIndex]);
    this.spent.poseMs += performance.now() - t0;
    this.requestRender();
  }

  // Each sensor's newest sample in `frame`, else the one shown before (reset with the scene).
  carrySamples(frame) {
    const fresh = newestSamples([frame], 0, this.sensorCount);
    this.carried = fresh.map((s, i) => s ?? this.carried?.[i] ?? null);
    return this.carried;
  }

  frameCamera(objectPose) {
    const target = objectPose ? new THREE.Vector3(objectPose[0], objectPose[1], objectPose[2]) : new THREE.Vector3(0, 0, 0.1);
    target.z += 0.06; // the hand above the object matters as much as the object
    this.aim(target, target.clone().add(new THREE.Vector3(0.44, -0.38, 0.26)));
    this.framed = true;
  }

  // The object's centre in canvas pixels (for tests and tooltips); null without an object.
  objectOnScreen() {
    const g = this.bodies[this.objectIndex];
    if (!g) return null;
    const v = g.getWorldPosition(new THREE.Vector3()).project(this.camera);
    const c = this.renderer.domElement;
    return { x: ((v.x + 1) / 2) * c.clientWidth, y: ((1 - v.y) / 2) * c.clientHeight };
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      if (this.destroyed) return;
      const t0 = performance.now();
      this.renderer.render(this.scene, this.camera);
      this.spent.renderMs += performance.now() - t0;
      this.spent.frames += 1;
      if (this.root.visible) this.disposeRetired(); // the new scene holds the programs now
    });
  }

  // Playback started or stopped. With a software rasteriser, frames while playing are drawn at
  // half the resolution (a quarter of the pixels), which keeps the motion fluid; a paused view
  // is drawn at full resolution again.
  setPlaying(on) {
    const ratio = this.software && on ? this.fullPixelRatio / 2 : this.fullPixelRatio;
    if (ratio === this.renderer.getPixelRatio()) return;
    this.renderer.setPixelRatio(ratio);
    this.resize();
  }

  // Main-thread time the 3D view took since the last reset: {frames (renders), renderMs
  // (three.js render calls), poseMs (posing bodies, contacts and pad cells)} [ms], and the last
  // render's draw calls and triangles.
  timing(reset = false) {
    const { calls, triangles } = this.renderer.info.render; // of the last render
    const t = { ...this.spent, calls, triangles, software: this.software, pixelRatio: this.renderer.getPixelRatio() };
    if (reset) this.spent = { frames: 0, renderMs: 0, poseMs: 0 };
    return t;
  }
}

// Whether WebGL is drawn by a CPU rasteriser: the renderer's name (WEBGL_debug_renderer_info)
// on a probe context, released right away.
function isSoftwareWebGL() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return false;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

// The grasped object's body: the one named like the trial's object, else the last rigid body
// that is not part of the robot (SDH or LWA3 links).
function findObject(bodies, objectName) {
  const exact = bodies.findIndex((b) => b.name === objectName);
  if (exact >= 0) return exact;
  for (let i = bodies.length - 1; i >= 0; --i) {
    const b = bodies[i];
    if (b.kind === 'rigid' && !/^(sdh|lwa3)_/.test(b.name ?? '')) return i;
  }
  return -1;
}
