// Scene geometry (docs/http-api.md "Scene") → three.js objects. One Group per body, whose
// transform is set from each frame's pose; each geom is a child placed by its pose in the body
// frame. graspsim's cylinders and capsules lie along their z axis; three.js builds them along y,
// so they are turned once here.
import * as THREE from 'three';

const DEFAULT_COLOR = [0.7, 0.7, 0.72, 1];

export function applyPose(object, pose) {
  // Spec pose: {"p": [x, y, z], "q": [w, x, y, z]}; missing parts mean identity.
  const p = pose?.p ?? [0, 0, 0];
  const q = pose?.q ?? [1, 0, 0, 0];
  object.position.set(p[0], p[1], p[2]);
  object.quaternion.set(q[1], q[2], q[3], q[0]).normalize();
}

function shapeOf(geom) {
  switch (geom.type) {
    case 'box': {
      const [x, y, z] = geom.size ?? [0.01, 0.01, 0.01];
      return new THREE.BoxGeometry(x, y, z);
    }
    case 'sphere':
      return new THREE.SphereGeometry(geom.radius, 32, 16);
    case 'cylinder':
      return new THREE.CylinderGeometry(geom.radius, geom.radius, geom.length, 32).rotateX(Math.PI / 2);
    case 'capsule':
      return new THREE.CapsuleGeometry(geom.radius, geom.length, 8, 24).rotateX(Math.PI / 2);
    case 'mesh': {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(geom.vertices ?? [], 3));
      g.setIndex(geom.triangles ?? []);
      // Averaged vertex normals: smooth on curved meshes; meshes sharing vertices across sharp
      // edges shade a little soft there, which is fine for inspection.
      g.computeVertexNormals();
      return g;
    }
    default:
      return null;
  }
}

function materialOf(color) {
  const [r, g, b, a] = color ?? DEFAULT_COLOR;
  return new THREE.MeshStandardMaterial({
    color: new THREE.Color().setRGB(r, g, b, THREE.SRGBColorSpace),
    roughness: 0.75,
    metalness: 0.05,
    transparent: a < 1,
    opacity: a ?? 1,
    side: THREE.DoubleSide,
  });
}

// Frees what three.js holds on the GPU (and in its caches) for everything below `object`: the
// geometries, materials and their textures, and instanced meshes' per-instance buffers. Removing
// an object from the scene frees none of this; a viewer that opens trial after trial must.
export function disposeTree(object) {
  object.traverse((o) => {
    if (o.isInstancedMesh) o.dispose(); // instanceMatrix / instanceColor
    o.geometry?.dispose();
    for (const material of [o.material ?? []].flat()) disposeMaterial(material);
  });
}

function disposeMaterial(material) {
  for (const value of Object.values(material)) if (value?.isTexture) value.dispose();
  material.dispose();
}

// Returns {groups: Group per body (scene order), unknown: names of geoms whose type we don't draw}.
export function buildBodies(scene) {
  const groups = [];
  const unknown = [];
  for (const body of scene.bodies ?? []) {
    const group = new THREE.Group();
    group.name = body.name ?? '';
    group.userData.kind = body.kind;
    for (const geom of body.geoms ?? []) {
      const shape = shapeOf(geom);
      if (!shape) {
        unknown.push(`${body.name}/${geom.name ?? geom.type}`);
        continue;
      }
      const mesh = new THREE.Mesh(shape, materialOf(geom.color));
      mesh.name = geom.name ?? '';
      applyPose(mesh, geom.pose);
      mesh.castShadow = true;
      mesh.receiveShadow = true;
      group.add(mesh);
    }
    groups.push(group);
  }
  return { groups, unknown };
}

// Frame pose [x, y, z, qw, qx, qy, qz] (body frame in the world) onto a Group.
export function setWorldPose(group, pose) {
  if (!pose || pose.length < 7) return;
  group.position.set(pose[0], pose[1], pose[2]);
  group.quaternion.set(pose[4], pose[5], pose[6], pose[3]).normalize();
}
