// The viewer at the size of a whole office storey (issue: 10,000 keyframes, 500 walls, 200
// doors): a generated scene graph -> lintel view -> headless Chromium. Prints one table: page
// size, lintel view's time, the page's time to first frame, and frames per second while the
// camera orbits, in the 3D and the top-down view; medians of RUNS page loads.
//   node bench/view/viewer_size_bench.mjs [LINTEL] [RUNS]     (default build/lintel, 3)
// Needs the viewer's packages (scripts/setup) and Debian's chromium. Chromium draws with
// SwiftShader (no GPU on this machine): frame rates are those of a CPU renderer.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openPage } from '../../viewer/tests/browser.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const lintel = process.argv[2] || join(here, '../../build/lintel');
const runs = Number(process.argv[3] || 3);

// A 10 x 10 grid of 5 x 3.7 m rooms (50 x 37 m); every side of a room is a wall split in
// pieces (3 along x, 2 along y: 550 walls); a door in every inner side and in the 20 sides
// along two outer walls (200 doors),
// every other one closed; 10,000 keyframes walking the rooms in rows, back and forth.
function storey() {
  const nx = 10, ny = 10, sx = 5, sy = 3.7, top = 2.6;
  const g = { format: 'lintel-scene-graph', version: 2, up: [0, 0, 1], keyframes: [], walls: [],
    grounds: [], doors: [], passages: [], windows: [], rooms: [], floors: [], edges: [] };
  const roomId = (i, j) => `r${j * nx + i}`;
  const wallsOfRoom = new Map();
  const addWall = (a, b, rooms) => {
    const id = `w${g.walls.length}`;
    const d = [b[0] - a[0], b[1] - a[1]];
    const len = Math.hypot(...d);
    const n = [-d[1] / len, d[0] / len, 0];
    g.walls.push({ id, plane: [...n, -(n[0] * a[0] + n[1] * a[1])], segment: [[...a, 0], [...b, 0]],
      bottom: 0, top, length: len, thickness: 0.12, support_cells: Math.round(len * top * 400), keyframes: 20 });
    for (const r of rooms) {
      if (!wallsOfRoom.has(r)) wallsOfRoom.set(r, []);
      wallsOfRoom.get(r).push(id);
    }
    return id;
  };
  const doorIn = (wall, c, along, rooms) => {
    const k = g.doors.length;
    const closed = k % 2 === 1;
    const w = g.walls.find((x) => x.id === wall);
    g.doors.push({ id: `d${k}`, centroid: [c[0], c[1], 1.025], width: 0.9, height: 2.05,
      state: closed ? 'closed' : 'open', wall, plane: closed ? w.plane : [along[0], along[1], 0, -(along[0] * c[0] + along[1] * c[1])],
      closed_votes: closed ? 100 : 0, open_votes: closed ? 0 : 100, keyframes: 10 });
    const q = `q${g.passages.length}`;
    g.passages.push({ id: q, centroid: [c[0], c[1], 1.025], width: 0.9, height: 2.05, kind: 'doorway',
      traversable: !closed, wall, door: `d${k}`, confidence: 0.9, evidence: { traversals: closed ? 0 : 2, opening: true, door: true } });
    g.edges.push({ from: `d${k}`, to: wall, relation: 'door_in_wall' }, { from: q, to: wall, relation: 'passage_in_wall' },
      { from: q, to: `d${k}`, relation: 'passage_door' });
    for (const r of rooms) g.edges.push({ from: q, to: r, relation: 'joins' });
  };
  // Sides along x (y = j * sy), three pieces; the door in the middle one.
  for (let j = 0; j <= ny; j++) {
    for (let i = 0; i < nx; i++) {
      const rooms = [j > 0 && roomId(i, j - 1), j < ny && roomId(i, j)].filter(Boolean);
      const y = j * sy;
      const cuts = [0, 1.6, 3.4, 5].map((t) => i * sx + t);
      for (let p = 0; p < 3; p++) {
        const id = addWall([cuts[p], y], [cuts[p + 1], y], rooms);
        if (p === 1 && (rooms.length === 2 || j === 0)) doorIn(id, [i * sx + 2.5, y], [0, 1], rooms);
      }
    }
  }
  // Sides along y (x = i * sx), two pieces; the door in the longer one.
  for (let i = 0; i <= nx; i++) {
    for (let j = 0; j < ny; j++) {
      const rooms = [i > 0 && roomId(i - 1, j), i < nx && roomId(i, j)].filter(Boolean);
      const x = i * sx;
      const cuts = [0, 1.2, 3.7].map((t) => j * sy + t);
      for (let p = 0; p < 2; p++) {
        const id = addWall([x, cuts[p]], [x, cuts[p + 1]], rooms);
        if (p === 1 && (rooms.length === 2 || i === 0)) doorIn(id, [x, j * sy + 2.45], [1, 0], rooms);
      }
    }
  }
  g.grounds.push({ id: 'g0', plane: [0, 0, 1, 0], height: 0, area: nx * sx * ny * sy, keyframes: 1000 });
  g.floors.push({ id: 'f0', height: 0 });
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const id = roomId(i, j);
      const [x0, y0] = [i * sx + 0.1, j * sy + 0.1];
      const [x1, y1] = [(i + 1) * sx - 0.1, (j + 1) * sy - 0.1];
      g.rooms.push({ id, polygon: [[x0, y0], [x1, y0], [x1, y1], [x0, y1]], centroid: [(x0 + x1) / 2, (y0 + y1) / 2],
        area: (x1 - x0) * (y1 - y0), kind: 'room', name: null });
      g.edges.push({ from: 'f0', to: id, relation: 'floor_has_room' });
      for (const w of wallsOfRoom.get(id)) g.edges.push({ from: id, to: w, relation: 'room_bounded_by' });
    }
  }
  // The walk: rows of rooms, back and forth, 100 keyframes a room, looking where it goes.
  const n = 10000;
  for (let k = 0; k < n; k++) {
    const room = Math.floor(k / 100);
    const j = Math.floor(room / nx);
    const i = j % 2 === 0 ? room % nx : nx - 1 - (room % nx);
    const t = (k % 100) / 100;
    const dir = j % 2 === 0 ? 1 : -1;
    const pos = [i * sx + sx / 2 + dir * (t - 0.5) * 3, j * sy + sy / 2 + 0.6 * Math.sin(t * 6.28), 1.4];
    // Camera z along the walk (x, or -x), y down: the rotation's quaternion.
    const q = dir > 0 ? [-0.5, 0.5, -0.5, 0.5] : [0.5, 0.5, -0.5, -0.5];
    const id = `k${k}`;
    g.keyframes.push({ id, timestamp: 1000 + k / 30, position: pos, orientation: q });
    for (const w of wallsOfRoom.get(roomId(i, j)).slice(0, 3)) g.edges.push({ from: id, to: w, relation: 'observes' });
  }
  return g;
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const dir = mkdtempSync(join(tmpdir(), 'lintel-view-bench-'));
const graph = storey();
const graphFile = join(dir, 'scene_graph.json');
writeFileSync(graphFile, JSON.stringify(graph));
const pageFile = join(dir, 'map.html');
const viewMs = [];
for (let r = 0; r < runs; r++) {
  const t0 = performance.now();
  execFileSync(lintel, ['view', graphFile, '-o', pageFile], { stdio: 'pipe' });
  viewMs.push(performance.now() - t0);
}

const browser = await launch();
const rows = { first: [], fps3d: [], fpsTop: [] };
let software = false;
for (let r = 0; r < runs; r++) {
  const { page, errors } = await openPage(browser, pageFile);
  if (errors.length) throw new Error(`console errors: ${errors.join('; ')}`);
  rows.first.push(await page.evaluate(() => window.lintelViewer.firstFrameMs));
  software = await page.evaluate(() => window.lintelViewer.software());
  rows.fps3d.push(await page.evaluate(() => window.lintelViewer.orbitFps(3)));
  await page.click('#view-top');
  rows.fpsTop.push(await page.evaluate(() => window.lintelViewer.orbitFps(3)));
  await page.close();
}
await browser.close();

const counts = ['keyframes', 'walls', 'doors', 'passages', 'rooms'].map((k) => `${graph[k].length} ${k}`).join(', ');
console.log(`viewer size bench: ${counts}, ${graph.edges.length} edges; ${runs} runs, medians; 1280 x 800, renderer ${software ? 'software (SwiftShader)' : 'GPU'}`);
console.log('| measure | value |');
console.log('|---|---|');
console.log(`| scene_graph.json | ${(statSync(graphFile).size / 1e6).toFixed(1)} MB |`);
console.log(`| page (map.html) | ${(statSync(pageFile).size / 1e6).toFixed(1)} MB |`);
console.log(`| lintel view (read, 9,900 routes, write) | ${median(viewMs).toFixed(0)} ms |`);
console.log(`| time to first frame (navigation to first render) | ${median(rows.first).toFixed(0)} ms |`);
console.log(`| frames per second, 3D orbit | ${median(rows.fps3d).toFixed(1)} |`);
console.log(`| frames per second, top-down | ${median(rows.fpsTop).toFixed(1)} |`);
