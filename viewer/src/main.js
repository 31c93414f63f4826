// The page of `lintel view` (docs/viewer.md): the scene graph in 3D, its layers toggled, a node
// picked for the side panel, and the route between two rooms clicked one after the other.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import { buildObjects, relationLines, roomColour, routeObject, selectionObject } from './objects.js';
import { buildLayerPanel, buildLegend, buildStoreyPanel, showNode, showRoute, updateScaleBar } from './ui.js';

function readData() {
  const script = document.getElementById('lintel-view-data');
  if (!script) throw new Error('this page holds no map: write one with lintel view SCENE_GRAPH.json');
  const data = JSON.parse(script.textContent);
  if (data.format !== 'lintel-view' || data.version !== 1) {
    throw new Error(`this page's data is ${data.format} version ${data.version}, not lintel-view 1`);
  }
  return data;
}

// Node lookups: each node by id (keyframes made from their arrays), and each node's edges.
function indexGraph(data) {
  const nodes = new Map(data.nodes.map((n) => [n.id, n]));
  const kf = data.keyframes;
  const keyframeIndex = new Map(kf.ids.map((id, i) => [id, i]));
  const edgesOf = new Map();
  for (const e of data.edges) {
    for (const end of [e.from, e.to]) {
      if (!edgesOf.has(end)) edgesOf.set(end, []);
      edgesOf.get(end).push(e);
    }
  }
  const node = (id) => {
    if (nodes.has(id)) return nodes.get(id);
    const i = keyframeIndex.get(id);
    if (i === undefined) return null;
    return {
      id, kind: 'keyframe', layer: 'keyframes',
      anchor: kf.positions.slice(3 * i, 3 * i + 3),
      attributes: {
        timestamp: kf.timestamps[i], position: kf.positions.slice(3 * i, 3 * i + 3),
        orientation: kf.orientations.slice(4 * i, 4 * i + 4),
      },
    };
  };
  return { node, edgesOf: (id) => edgesOf.get(id) || [], anchorOf: (id) => node(id)?.anchor };
}

function softwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  return /swiftshader|llvmpipe|software/i.test(name);
}

// The size of the bounds in the plan frame (e1, e2): what a top-down view has to show.
function planSize(frame, lo, hi) {
  const e1 = new THREE.Vector3(...frame.e1);
  const e2 = new THREE.Vector3(...frame.e2);
  const min = new THREE.Vector2(Infinity, Infinity);
  const max = new THREE.Vector2(-Infinity, -Infinity);
  for (let i = 0; i < 8; i++) {
    const c = new THREE.Vector3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    const p = new THREE.Vector2(e1.dot(c), e2.dot(c));
    min.min(p);
    max.max(p);
  }
  return max.sub(min);
}

class Viewer {
  constructor(data) {
    this.data = data;
    this.graph = indexGraph(data);
    this.up = new THREE.Vector3(...data.frame.up);
    this.e2 = new THREE.Vector3(...data.frame.e2);
    this.lo = new THREE.Vector3(...data.bounds.min);
    this.hi = new THREE.Vector3(...data.bounds.max);
    this.centre = this.lo.clone().add(this.hi).multiplyScalar(0.5);
    this.extent = Math.max(2, this.hi.clone().sub(this.lo).length());
    this.planSize = planSize(data.frame, this.lo, this.hi);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#f4f3ef');
    const sky = new THREE.HemisphereLight('#ffffff', '#b8b0a0', 2.2);
    sky.position.copy(this.up);  // sky above the map's floor, whatever the world's axes
    // A low sun, so walls facing different ways get different shades.
    const sun = new THREE.DirectionalLight('#ffffff', 0.9);
    sun.position.copy(this.up).add(new THREE.Vector3(...data.frame.e1).multiplyScalar(0.8))
      .add(new THREE.Vector3(...data.frame.e2).multiplyScalar(-0.5));
    this.scene.add(sky, sun);
    this.relations = new Map();
    this.lastRoom = null;
    this.frames = 0;
    this.setUpRenderers();
    this.setUpCameras();
    this.addObjects();
    this.setUpPicking();
    this.buildPage();
    window.addEventListener('resize', () => this.resize());
    this.resize();
  }

  setUpRenderers() {
    const view = document.getElementById('view');
    // A software rasteriser (SwiftShader, llvmpipe: no GPU) pays for every sample it draws.
    this.software = softwareRenderer();
    this.renderer = new THREE.WebGLRenderer({ antialias: !this.software });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    view.append(this.renderer.domElement);
    this.labels = new CSS2DRenderer();
    this.labels.domElement.className = 'labels';
    view.append(this.labels.domElement);
  }

  setUpCameras() {
    const element = this.renderer.domElement;
    this.perspective = new THREE.PerspectiveCamera(50, 1, 0.05, this.extent * 20);
    this.perspective.up.copy(this.up);
    this.orbit = new OrbitControls(this.perspective, element);
    this.ortho = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.05, this.extent * 20);
    this.ortho.up.copy(this.e2);  // plan y up the screen, plan x to the right: as floorplan.svg
    this.pan = new OrbitControls(this.ortho, element);
    this.pan.enableRotate = false;
    for (const controls of [this.orbit, this.pan]) {
      controls.screenSpacePanning = true;
      controls.addEventListener('change', () => this.requestRender());
    }
    this.resetView();
    this.setTopDown(false);
  }

  resetView() {
    const side = new THREE.Vector3(...this.data.frame.e1).cross(this.up).normalize();  // -e2
    this.perspective.position.copy(this.centre).addScaledVector(side, 0.8 * this.extent)
      .addScaledVector(this.up, 0.7 * this.extent);
    this.orbit.target.copy(this.centre);
    this.ortho.position.copy(this.centre).addScaledVector(this.up, this.extent * 5);
    this.ortho.zoom = 1;
    this.pan.target.copy(this.centre);
    this.orbit.update();
    this.pan.update();
    this.resize();
  }

  setTopDown(on) {
    document.getElementById('tooltip').hidden = true;
    this.topDown = on;
    this.camera = on ? this.ortho : this.perspective;
    this.orbit.enabled = !on;
    this.pan.enabled = on;
    document.body.classList.toggle('top-down', on);
    this.requestRender();
  }

  addObjects() {
    const { layers, pickable, storeys } = buildObjects(this.data);
    this.layers = layers;
    this.pickable = pickable;
    this.storeys = storeys;
    for (const group of storeys.values()) this.scene.add(group);
    for (const objects of Object.values(layers)) for (const o of objects) if (!o.parent) this.scene.add(o);
    this.selection = null;
    this.route = null;
  }

  setLayer(name, on) {
    if (name.startsWith('storey:')) {
      const group = this.storeys.get(name.slice('storey:'.length));
      if (group) group.visible = on;
    } else if (name.startsWith('relation:')) {
      const relation = name.slice('relation:'.length);
      if (on && !this.relations.has(relation)) {
        const lines = relationLines(this.data, this.graph.anchorOf, relation);
        this.relations.set(relation, lines);
        this.scene.add(lines);
      }
      if (this.relations.has(relation)) this.relations.get(relation).visible = on;
    } else {
      for (const o of this.layers[name] || []) o.visible = on;
    }
    this.requestRender();
  }

  // A click (a press that did not drag) picks; moving shows what is under the pointer.
  setUpPicking() {
    this.raycaster = new THREE.Raycaster();
    const element = this.renderer.domElement;
    let down = null;
    element.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
    element.addEventListener('pointerup', (e) => {
      if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 5) this.click(this.pick(e));
      down = null;
    });
    element.addEventListener('pointermove', (e) => this.hover(e));
    element.addEventListener('pointerleave', () => { document.getElementById('tooltip').hidden = true; });
  }

  pick(event) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1);
    this.camera.updateMatrixWorld();  // the camera may have moved since the last frame
    this.raycaster.setFromCamera(ndc, this.camera);
    this.raycaster.params.Points.threshold = 6 * this.metresPerPixel();
    const visible = (o) => { for (let p = o; p; p = p.parent) if (!p.visible) return false; return true; };
    const candidates = this.pickable.filter(visible);
    const hits = this.raycaster.intersectObjects(candidates, false);
    if (!hits.length) return null;
    // A door lies in its wall and a passage in its opening: among hits as near as the nearest
    // (2 cm), the kind listed first in `pickable` wins.
    const near = hits.filter((h) => h.distance < hits[0].distance + 0.02);
    near.sort((a, b) => candidates.indexOf(a.object) - candidates.indexOf(b.object));
    return near[0].object.userData.idOf(near[0]);
  }

  hover(event) {
    const tip = document.getElementById('tooltip');
    const id = event.buttons ? null : this.pick(event);
    const node = id && this.graph.node(id);
    tip.hidden = !node;
    if (!node) return;
    tip.textContent = `${node.id} · ${node.kind}`;
    tip.style.left = `${event.clientX + 12}px`;
    tip.style.top = `${event.clientY + 12}px`;
  }

  click(id) {
    const node = id && this.graph.node(id);
    if (!node) {  // a click on nothing clears the selection and the route
      this.select(null);
      this.clearRoute();
      this.lastRoom = null;
      return;
    }
    const from = this.lastRoom;
    this.select(id);
    if (node.kind !== 'room') return;
    if (from && from !== id) this.showRouteBetween(from, id);
    this.lastRoom = id;
  }

  select(id) {
    if (this.selection) this.scene.remove(this.selection);
    this.selection = id ? selectionObject(this.data, id) : null;
    if (this.selection) this.scene.add(this.selection);
    this.selectedId = id;
    const panel = document.getElementById('info');
    if (id) {
      showNode(panel, this.graph.node(id), this.graph.edgesOf(id), (other) => this.select(other));
    } else {
      panel.replaceChildren();
      panel.textContent = 'Click a node for its attributes and relations; a room, then another, for the route.';
    }
    this.requestRender();
  }

  clearRoute() {
    if (this.route) this.scene.remove(this.route);
    this.route = null;
    this.routeKey = null;
    this.requestRender();
  }

  showRouteBetween(from, to) {
    if (this.route) this.scene.remove(this.route);
    const route = this.data.routes[`${from}>${to}`];
    this.route = route && route.found ? routeObject(route.path) : null;
    if (this.route) this.scene.add(this.route);
    this.routeKey = this.route ? `${from}>${to}` : null;
    showRoute(document.getElementById('info'), from, to, route, this.data.route_note);
    this.requestRender();
  }

  metresPerPixel() {
    const height = this.renderer.domElement.clientHeight || 1;
    if (this.topDown) return (this.ortho.top - this.ortho.bottom) / this.ortho.zoom / height;
    const distance = this.perspective.position.distanceTo(this.orbit.target);
    return (2 * distance * Math.tan(THREE.MathUtils.degToRad(this.perspective.fov) / 2)) / height;
  }

  resize() {
    const view = document.getElementById('view');
    const w = view.clientWidth || 1;
    const h = view.clientHeight || 1;
    this.renderer.setSize(w, h);
    this.labels.setSize(w, h);
    this.perspective.aspect = w / h;
    this.perspective.updateProjectionMatrix();
    // The top-down view frames the map's plan extent, as floorplan.svg does.
    const half = 0.55 * Math.max(this.planSize.y, this.planSize.x / (w / h), 1);
    Object.assign(this.ortho, { left: -half * (w / h), right: half * (w / h), top: half, bottom: -half });
    this.ortho.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => { this.pending = false; this.render(); });
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.labels.render(this.scene, this.camera);
    updateScaleBar(document.getElementById('scale'), this.metresPerPixel());
    this.frames++;
    if (this.frames === 1) window.lintelViewer.firstFrameMs = performance.now();
  }

  buildPage() {
    const d = this.data;
    document.title = `Lintel view: ${d.title}`;
    document.getElementById('title').textContent = d.title;
    const counts = [[d.keyframes.ids.length, 'keyframes'], [d.walls.length, 'walls'], [d.doors.length, 'doors'],
      [d.passages.length, 'passages'], [d.rooms.length, 'rooms'], [d.floors.length, 'floors']];
    document.getElementById('counts').textContent = counts.map(([n, w]) => `${n} ${w}`).join(' · ');
    const present = {
      trajectory: d.trajectory.length > 0, keyframes: d.keyframes.ids.length > 0, walls: d.walls.length > 0,
      points: d.points.positions.length > 0, grounds: d.grounds.length > 0, doors: d.doors.length > 0,
      windows: d.windows.length > 0, passages: d.passages.length > 0, rooms: d.rooms.length > 0,
      labels: d.rooms.length > 0,
    };
    const relationCounts = new Map();
    for (const e of d.edges) relationCounts.set(e.relation, (relationCounts.get(e.relation) || 0) + 1);
    buildLayerPanel(document.getElementById('layers'), present, [...relationCounts],
      (name, on) => this.setLayer(name, on));
    if (this.storeys.size > 1) {
      const floors = d.floors.filter((f) => this.storeys.has(f.id));
      buildStoreyPanel(document.getElementById('layers'), floors, (name, on) => this.setLayer(name, on));
    }
    buildLegend(document.getElementById('legend'), roomColour(0).getStyle());
    document.getElementById('view-3d').addEventListener('click', () => this.setTopDown(false));
    document.getElementById('view-top').addEventListener('click', () => this.setTopDown(true));
    document.getElementById('view-reset').addEventListener('click', () => this.resetView());
    this.select(null);
  }
}

// What the browser tests (viewer/tests) read and drive; nothing of the page depends on it.
function testHooks(viewer) {
  const project = (p) => {
    viewer.camera.updateMatrixWorld();
    const v = new THREE.Vector3(...p).project(viewer.camera);
    const rect = viewer.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((v.x + 1) / 2) * rect.width, y: rect.top + ((1 - v.y) / 2) * rect.height };
  };
  return {
    viewer,
    ready: true,
    // Screen position of a node: the middle of its quad (or its room's centre, or keyframe).
    screenPositionOf(id) {
      const find = (list) => list.find((x) => x.id === id);
      const quad = find(viewer.data.doors) || find(viewer.data.walls) || find(viewer.data.windows) ||
        find(viewer.data.passages);
      if (quad) {
        const c = quad.corners;
        return project([0, 1, 2].map((i) => (c[0][i] + c[2][i]) / 2));
      }
      const anchor = viewer.graph.anchorOf(id);
      return anchor ? project(anchor) : null;
    },
    visibleLayer(name) { return (viewer.layers[name] || []).some((o) => o.visible); },
    // Segments drawn for a relation (0 when hidden).
    relationShown(relation) {
      const lines = viewer.relations.get(relation);
      return lines?.visible ? lines.geometry.getAttribute('position').count / 2 : 0;
    },
    storeyShown(id) { return viewer.storeys.get(id)?.visible === true; },
    selected() { return viewer.selectedId; },
    routeShown() { return viewer.routeKey; },
    topDown() { return viewer.topDown; },
    software() { return viewer.software; },
    setTopDown(on) { viewer.setTopDown(on); },
    frames() { return viewer.frames; },
    // Renders for `seconds` while the camera orbits, for the size benchmark: frames per second.
    async orbitFps(seconds) {
      const start = performance.now();
      let n = 0;
      while (performance.now() - start < seconds * 1000) {
        if (viewer.topDown) {  // turn the plan under the camera
          viewer.ortho.up.applyAxisAngle(viewer.up, 0.01);
          viewer.ortho.lookAt(viewer.pan.target);
        } else {
          const offset = viewer.perspective.position.clone().sub(viewer.orbit.target);
          viewer.perspective.position.copy(viewer.orbit.target).add(offset.applyAxisAngle(viewer.up, 0.01));
          viewer.orbit.update();
        }
        viewer.render();
        n++;
        await new Promise((resolve) => requestAnimationFrame(resolve));
      }
      return (n * 1000) / (performance.now() - start);
    },
  };
}

function main() {
  try {
    const viewer = new Viewer(readData());
    window.lintelViewer = testHooks(viewer);
  } catch (error) {
    document.getElementById('info').textContent = `Lintel view: ${error.message}`;
    window.lintelViewer = { ready: false, error: error.message };
    throw error;
  }
}

main();
