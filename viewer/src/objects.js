// The three.js objects of a page's data (docs/viewer.md "Page data"). The geometry is already in
// world coordinates (lintel view made it); here it only becomes buffers. Each kind of node is one
// merged mesh, so 10,000 keyframes or 500 walls cost a handful of draw calls, and every mesh
// keeps the node id of each of its triangles (or points) for picking.
import * as THREE from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { colours, roomPalette, passageColour, doorColour } from './colours.js';

// Quads (4 corners each; `quadsOf` gives an item's) as one mesh, two triangles a quad; picking
// maps each triangle back to its item's id.
// `offset` is the polygon offset: walls and floors are pushed back (1), what lies in them (doors,
// windows, passages: -1) pulled forward, so that coplanar faces do not flicker.
function quadMesh(items, quadsOf, colourOf, opacity, offset = 1) {
  const positions = [];
  const rgb = [];
  const triangleIds = [];
  const colour = new THREE.Color();
  for (const item of items) {
    colour.set(colourOf(item));
    for (const [a, b, c, d] of quadsOf(item)) {
      positions.push(...a, ...b, ...c, ...a, ...c, ...d);
      for (let i = 0; i < 6; i++) rgb.push(colour.r, colour.g, colour.b);
      triangleIds.push(item.id, item.id);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(rgb, 3));
  geometry.computeVertexNormals();
  const material = new THREE.MeshLambertMaterial({
    vertexColors: true, side: THREE.DoubleSide, transparent: opacity < 1, opacity,
    polygonOffset: true, polygonOffsetFactor: offset, polygonOffsetUnits: offset,
  });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.userData.idOf = (hit) => triangleIds[hit.faceIndex];
  return mesh;
}

// The outline of each ring (`ringsOf` gives an item's) as line segments, one colour an item.
function outlines(items, ringsOf, colourOf) {
  const positions = [];
  const rgb = [];
  const colour = new THREE.Color();
  for (const item of items) {
    colour.set(colourOf(item));
    for (const ring of ringsOf(item)) {
      for (let i = 0; i < ring.length; i++) {
        positions.push(...ring[i], ...ring[(i + 1) % ring.length]);
        rgb.push(colour.r, colour.g, colour.b, colour.r, colour.g, colour.b);
      }
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(rgb, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
}

function planOf(frame) {
  const e1 = new THREE.Vector3(...frame.e1);
  const e2 = new THREE.Vector3(...frame.e2);
  return (p) => new THREE.Vector2(e1.dot(new THREE.Vector3(...p)), e2.dot(new THREE.Vector3(...p)));
}

/// The floor plan's fill of the i-th room at 60 % over the ground, mixed here: opaque floors draw
/// faster than translucent ones.
export function roomColour(i) {
  return new THREE.Color(colours.ground).lerp(new THREE.Color(roomPalette[i % roomPalette.length]), 0.6);
}

// Room floors: each outline triangulated in plan coordinates, drawn at its storey's height.
function roomMesh(data) {
  const toPlan = planOf(data.frame);
  const positions = [];
  const rgb = [];
  const triangleRoom = [];
  const colour = new THREE.Color();
  for (const room of data.rooms) {
    if (room.outline.length < 3) continue;
    const contour = room.outline.map(toPlan);
    const triangles = THREE.ShapeUtils.triangulateShape(contour, []);
    // The floor plan's fills at 60 % over the ground, mixed here: opaque floors draw faster.
    colour.copy(roomColour(room.colourIndex));
    for (const triangle of triangles) {
      for (const v of triangle) {
        positions.push(...room.outline[v]);
        rgb.push(colour.r, colour.g, colour.b);
      }
      triangleRoom.push(room.id);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(rgb, 3));
  const mesh = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide }));
  mesh.userData.idOf = (hit) => triangleRoom[hit.faceIndex];
  // Floors a little above their storey's height, so the ground does not hide them.
  mesh.position.set(...data.frame.up).multiplyScalar(0.02);
  return mesh;
}

function roomLabels(data) {
  const group = new THREE.Group();
  for (const room of data.rooms) {
    const div = document.createElement('div');
    div.className = 'room-label';
    div.dataset.id = room.id;
    div.textContent = [room.id, room.name, room.kind].filter((s) => s).join(' · ');
    const label = new CSS2DObject(div);
    label.position.set(...room.centre);
    group.add(label);
  }
  return group;
}

// Frustums beyond this many are thinned by a stride (every keyframe keeps its point): 10,000
// cameras of 16 line ends each would cost a software renderer most of its frame.
const maxFrustums = 1500;

// A small frustum for keyframes (OpenCV axes: z forward, y down), and a point at the centre of
// every keyframe to pick it by.
function keyframeObjects(data) {
  const kf = data.keyframes;
  const stride = Math.max(1, Math.ceil(kf.ids.length / maxFrustums));
  const n = Math.ceil(kf.ids.length / stride);
  const corners = [[-0.1, -0.075, 0.12], [0.1, -0.075, 0.12], [0.1, 0.075, 0.12], [-0.1, 0.075, 0.12]];
  const q = new THREE.Quaternion();
  const c = new THREE.Vector3();
  const v = new THREE.Vector3();
  const lines = new Float32Array(n * 8 * 2 * 3);
  let o = 0;
  const put = (p) => { lines[o++] = p.x; lines[o++] = p.y; lines[o++] = p.z; };
  for (let i = 0; i < kf.ids.length; i += stride) {
    c.fromArray(kf.positions, 3 * i);
    q.fromArray(kf.orientations, 4 * i);
    const world = corners.map((k) => v.set(...k).applyQuaternion(q).add(c).clone());
    for (let k = 0; k < 4; k++) {
      put(c); put(world[k]);
      put(world[k]); put(world[(k + 1) % 4]);
    }
  }
  const frustumGeometry = new THREE.BufferGeometry();
  frustumGeometry.setAttribute('position', new THREE.BufferAttribute(lines, 3));
  const frustums = new THREE.LineSegments(frustumGeometry,
    new THREE.LineBasicMaterial({ color: colours.keyframe, transparent: true, opacity: 0.7 }));
  const centreGeometry = new THREE.BufferGeometry();
  centreGeometry.setAttribute('position', new THREE.Float32BufferAttribute(kf.positions, 3));
  const centres = new THREE.Points(centreGeometry,
    new THREE.PointsMaterial({ color: colours.keyframe, size: 5, sizeAttenuation: false }));
  centres.userData.idOf = (hit) => kf.ids[hit.index];
  return { frustums, centres };
}

function trajectoryLine(data) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(data.trajectory, 3));
  return new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colours.trajectory }));
}

function pointCloud(data) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(data.points.positions, 3));
  const rgb = Float32Array.from(data.points.colors, (c) => c / 255);
  geometry.setAttribute('color', new THREE.BufferAttribute(rgb, 3));
  return new THREE.Points(geometry,
    new THREE.PointsMaterial({ vertexColors: true, size: 2, sizeAttenuation: false }));
}

// The objects of one storey's walls, grounds, doors, windows, passages and rooms (`part`: the
// page's data with only that storey's items), by layer toggle name.
function storeyObjects(part) {
  const one = (item) => [item.corners];
  const opening = (p) => (p.traversable ? passageColour(p) : colours.blocked);
  return {
    walls: [quadMesh(part.walls, (w) => w.panels, () => colours.wallFace, 1),
      quadMesh(part.walls, (w) => w.caps, () => colours.wall, 1),
      outlines(part.walls, (w) => w.panels, () => colours.wall)],
    grounds: [quadMesh(part.grounds, one, () => colours.ground, 1)],
    doors: [quadMesh(part.doors, (d) => [d.corners, d.top], doorColour, 0.95, -1),
      outlines(part.doors, one, doorColour)],
    windows: [quadMesh(part.windows, one, () => colours.windowFill, 0.7, -1),
      outlines(part.windows, one, () => colours.window)],
    passages: [quadMesh(part.passages, one, opening, 0.25, -1),
      quadMesh(part.passages, (p) => [p.sill], opening, 1, -1), outlines(part.passages, one, opening)],
    rooms: [roomMesh(part)],
    labels: [roomLabels(part)],
  };
}

const storeyKinds = ['walls', 'grounds', 'doors', 'windows', 'passages', 'rooms'];

/// Every object of the page, by layer toggle name (the UI's check boxes), and one group per
/// storey (the storey toggles) holding that storey's building components and structure.
export function buildObjects(data) {
  data.rooms.forEach((room, i) => { room.colourIndex = i; });
  const storeyIds = [...data.floors.map((f) => f.id), null];
  const layers = {
    trajectory: [trajectoryLine(data)],
    keyframes: [],
    points: data.points.positions.length ? [pointCloud(data)] : [],
  };
  const keyframes = keyframeObjects(data);
  layers.keyframes.push(keyframes.frustums, keyframes.centres);
  const storeys = new Map();
  const byKind = [];
  for (const storey of storeyIds) {
    const part = { ...data };
    for (const kind of storeyKinds) part[kind] = data[kind].filter((item) => (item.storey ?? null) === storey);
    if (storeyKinds.every((kind) => part[kind].length === 0)) continue;
    const group = new THREE.Group();
    const objects = storeyObjects(part);
    for (const [name, list] of Object.entries(objects)) {
      layers[name] = [...(layers[name] || []), ...list];
      group.add(...list);
    }
    storeys.set(storey, group);
    byKind.push(objects);
  }
  // What a click can hit, in the order it is tried: small things before the walls they sit in.
  const pickable = [
    ...byKind.flatMap((o) => [o.doors[0], o.windows[0], o.passages[0], o.passages[1]]),
    keyframes.centres,
    ...byKind.flatMap((o) => [o.walls[0], o.walls[1], o.rooms[0], o.grounds[0]]),
  ];
  return { layers, pickable, storeys };
}

/// Lines from each edge's source node to its target, one object per relation.
export function relationLines(data, anchorOf, relation) {
  const positions = [];
  for (const e of data.edges) {
    if (e.relation !== relation) continue;
    const a = anchorOf(e.from);
    const b = anchorOf(e.to);
    if (a && b) positions.push(...a, ...b);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({
    color: colours.relation, transparent: true, opacity: 0.55,
  }));
}

/// A route's path as a tube (WebGL lines are one pixel wide), with a ball at each end.
export function routeObject(path) {
  const group = new THREE.Group();
  const points = path.map((p) => new THREE.Vector3(...p));
  // Drawn over everything: a route behind a wall is still the route.
  const material = new THREE.MeshBasicMaterial({ color: colours.route, depthTest: false, transparent: true, opacity: 0.9 });
  if (points.length >= 2) {
    const curve = new THREE.CurvePath();
    for (let i = 1; i < points.length; i++) curve.add(new THREE.LineCurve3(points[i - 1], points[i]));
    const tube = new THREE.Mesh(new THREE.TubeGeometry(curve, Math.max(8, 4 * points.length), 0.05, 8), material);
    tube.renderOrder = 9;
    group.add(tube);
  }
  for (const p of [points[0], points[points.length - 1]]) {
    if (!p) continue;
    const ball = new THREE.Mesh(new THREE.SphereGeometry(0.12, 16, 12), material);
    ball.renderOrder = 9;
    ball.position.copy(p);
    group.add(ball);
  }
  return group;
}

/// The outline of one node, drawn over it while it is selected.
export function selectionObject(data, id) {
  const find = (list) => list.find((x) => x.id === id);
  const quad = find(data.doors) || find(data.windows) || find(data.passages) || find(data.grounds) ||
    find(data.walls);
  const room = find(data.rooms);
  const ring = quad ? quad.corners : room ? room.outline : null;
  const material = new THREE.LineBasicMaterial({ color: colours.selection, depthTest: false });
  if (ring) {
    const geometry = new THREE.BufferGeometry().setFromPoints(ring.map((p) => new THREE.Vector3(...p)));
    const loop = new THREE.LineLoop(geometry, material);
    loop.renderOrder = 10;
    return loop;
  }
  const k = data.keyframes.ids.indexOf(id);
  if (k < 0) return null;
  const ball = new THREE.Mesh(new THREE.SphereGeometry(0.1, 12, 8),
    new THREE.MeshBasicMaterial({ color: colours.selection, depthTest: false }));
  ball.position.fromArray(data.keyframes.positions, 3 * k);
  ball.renderOrder = 10;
  return ball;
}
