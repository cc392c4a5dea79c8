// Builds three.js objects from the page's data (see include/qmp/view/scene.h):
// meshes decoded once and shared, the robot and its ghosts as one group per
// drawn link, the world's obstacles, and each level's roadmap.
import * as THREE from 'three';
import { Line2 } from 'three/examples/jsm/lines/Line2.js';
import { LineGeometry } from 'three/examples/jsm/lines/LineGeometry.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';

/// Base64 to bytes; the native decoder where the browser has one.
export function decodeBase64(text) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text);
  const binary = atob(text);
  const out = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) out[i] = binary.charCodeAt(i);
  return out;
}

// The data is little-endian, which is every browser's typed-array order.
export function float32(text) {
  const b = decodeBase64(text);
  return new Float32Array(b.buffer, b.byteOffset, b.byteLength >> 2);
}

export function uint32(text) {
  const b = decodeBase64(text);
  return new Uint32Array(b.buffer, b.byteOffset, b.byteLength >> 2);
}

export function uint16(text) {
  const b = decodeBase64(text);
  return new Uint16Array(b.buffer, b.byteOffset, b.byteLength >> 1);
}

/// A page mesh's vertex positions (16-bit, over its bounding box: see
/// include/qmp/view/scene.h) as Float32, which is what the GPU is given.
export function meshPositions(mesh) {
  const q = uint16(mesh.positions);
  const out = new Float32Array(q.length);
  const [x0, y0, z0] = mesh.min;
  const [sx, sy, sz] = mesh.step;
  for (let i = 0; i < q.length; i += 3) {
    out[i] = x0 + q[i] * sx;
    out[i + 1] = y0 + q[i + 1] * sy;
    out[i + 2] = z0 + q[i + 2] * sz;
  }
  return out;
}

/// A page mesh's triangles: Uint16 indices where it has few enough vertices.
export function meshIndices(mesh) {
  return mesh.indexBytes === 2 ? uint16(mesh.indices) : uint32(mesh.indices);
}

export const LEVEL_COLOURS = ['#1f77b4', '#e8710a', '#2ca02c', '#9467bd', '#d62728', '#17becf',
  '#8c564b', '#e377c2'];

/// Geometries, one per mesh of the data and per primitive size, shared by
/// the robot, its ghosts and the world.
export class GeometryCache {
  constructor(meshes) {
    this.meshes = meshes;
    this.built = new Map();
    this.triangles = 0;
  }

  get(shape) {
    const key = shape.kind === 'mesh' ? `mesh:${shape.mesh}` : `${shape.kind}:${shape.size.join(',')}`;
    let g = this.built.get(key);
    if (!g) {
      g = this.make(shape);
      // Positions only, as the meshes have: the materials shade by face, and
      // a primitive with normals needed a shader program of its own (on
      // SwiftShader, each program costs the first frame its compilation).
      g.deleteAttribute('normal');
      g.deleteAttribute('uv');
      this.built.set(key, g);
    }
    return g;
  }

  make(shape) {
    const s = shape.size;
    switch (shape.kind) {
      case 'box':
        return new THREE.BoxGeometry(s[0], s[1], s[2]);
      case 'sphere':
        return new THREE.SphereGeometry(s[0], 32, 16);
      case 'cylinder':
        // URDF cylinders stand along z, three.js ones along y.
        return new THREE.CylinderGeometry(s[0], s[0], s[1], 32).rotateX(Math.PI / 2);
      default: {
        const m = this.meshes[shape.mesh];
        const g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.BufferAttribute(meshPositions(m), 3));
        g.setIndex(new THREE.BufferAttribute(meshIndices(m), 1));
        g.computeBoundingSphere();
        this.triangles += m.triangles;
        return g;
      }
    }
  }
}

function setPose(object, poses, offset) {
  object.position.set(poses[offset], poses[offset + 1], poses[offset + 2]);
  object.quaternion.set(poses[offset + 3], poses[offset + 4], poses[offset + 5], poses[offset + 6]);
}

/// A copy of the robot: a group per drawn link, each holding its parts.
export class RobotInstance {
  constructor(robot, geometries, materialOf) {
    this.group = new THREE.Group();
    this.links = robot.links.map((name) => {
      const link = new THREE.Group();
      link.name = name;
      this.group.add(link);
      return link;
    });
    for (const part of robot.parts) {
      const mesh = new THREE.Mesh(geometries.get(part), materialOf(part));
      setPose(mesh, part.origin, 0);
      this.links[part.link].add(mesh);
    }
  }

  /// Poses of every link at `frame` of `poses` (7 floats per link).
  showFrame(poses, frame) {
    const stride = this.links.length * 7;
    for (let l = 0; l < this.links.length; ++l) setPose(this.links[l], poses, frame * stride + l * 7);
  }

  /// Poses interpolated between `frame` and `frame + 1`: positions
  /// linearly, rotations by slerp (the short way).
  showBetween(poses, frame, fraction, qa, qb) {
    const stride = this.links.length * 7;
    for (let l = 0; l < this.links.length; ++l) {
      const a = frame * stride + l * 7;
      const b = a + stride;
      const link = this.links[l];
      link.position.set(
        poses[a] + (poses[b] - poses[a]) * fraction,
        poses[a + 1] + (poses[b + 1] - poses[a + 1]) * fraction,
        poses[a + 2] + (poses[b + 2] - poses[a + 2]) * fraction);
      qa.set(poses[a + 3], poses[a + 4], poses[a + 5], poses[a + 6]);
      qb.set(poses[b + 3], poses[b + 4], poses[b + 5], poses[b + 6]);
      link.quaternion.slerpQuaternions(qa, qb, fraction);
    }
  }
}

export function solidMaterial(colour, opacity = 1) {
  return new THREE.MeshPhongMaterial({
    color: colour,
    flatShading: true, // normals from the faces: meshes carry no normals
    side: THREE.DoubleSide, // mirrored (negative-scale) meshes turn inside out
    // three.js draws a see-through double-sided object twice, its back
    // faces then its front ones. One pass looks the same in one colour with
    // no depth writes; on SwiftShader, the ghosts' second passes were 40 %
    // of the Baxter page's first-frame triangles.
    forceSinglePass: true,
    transparent: opacity < 1,
    opacity,
    depthWrite: opacity >= 1,
    shininess: 30,
  });
}

export function buildWorld(world, geometries, material) {
  const group = new THREE.Group();
  group.name = 'world';
  for (const o of world) {
    const mesh = new THREE.Mesh(geometries.get(o), material);
    mesh.name = o.name;
    setPose(mesh, o.pose, 0);
    group.add(mesh);
  }
  return group;
}

export function fatLine(points, colour, width, resolution) {
  const geometry = new LineGeometry();
  geometry.setPositions(points);
  const material = new LineMaterial({ color: colour, linewidth: width, worldUnits: false });
  material.resolution.copy(resolution);
  const line = new Line2(geometry, material);
  line.computeLineDistances();
  return line;
}

/// One level's roadmap in the workspace: its vertices as points, its
/// edges as thin lines, and its solution path as a thick line.
export function buildLevel(level, colour, resolution) {
  const group = new THREE.Group();
  group.name = `level ${level.name}`;
  const roadmap = level.roadmap;
  if (!roadmap || roadmap.count === 0) return group;
  const points = float32(roadmap.points);
  const positions = new THREE.BufferAttribute(points, 3);
  const vertexGeometry = new THREE.BufferGeometry();
  vertexGeometry.setAttribute('position', positions);
  // Large roadmaps are drawn fainter, so that they read as a density and
  // the solution path stays visible through them.
  const size = roadmap.count < 1000 ? 4 : roadmap.count < 10000 ? 3 : 2;
  group.add(new THREE.Points(vertexGeometry, new THREE.PointsMaterial({
    color: colour, size, sizeAttenuation: false,
  })));
  if (roadmap.edgeCount > 0) {
    const edgeGeometry = new THREE.BufferGeometry();
    edgeGeometry.setAttribute('position', positions);
    edgeGeometry.setIndex(new THREE.BufferAttribute(uint32(roadmap.edges), 1));
    const opacity = Math.min(0.35, Math.max(0.03, 0.35 * Math.sqrt(1000 / roadmap.edgeCount)));
    group.add(new THREE.LineSegments(edgeGeometry, new THREE.LineBasicMaterial({
      color: colour, transparent: true, opacity, depthWrite: false,
    })));
  }
  if (roadmap.pathCount > 1) {
    const path = uint32(roadmap.path);
    const along = [];
    for (const i of path) along.push(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    group.add(fatLine(along, colour, 5, resolution));
  }
  return group;
}
