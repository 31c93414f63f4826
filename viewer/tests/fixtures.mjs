// The maps the browser tests view: the office of tests/data/view/office as it is, without its
// doors, and stacked into two storeys; each turned into a page by `lintel view`.
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
export const source = join(here, '../../tests/data/view/office');
export const lintel = process.env.LINTEL || join(here, '../../build/lintel');
export const outDir = process.env.LINTEL_VIEW_OUT || join(here, '../../build/viewer-tests');

const layers = ['keyframes', 'walls', 'grounds', 'doors', 'passages', 'windows', 'rooms', 'floors'];

// The office without doors: passages keep their openings, the edges to doors go.
function withoutDoors(g) {
  const doors = new Set(g.doors.map((d) => d.id));
  return {
    ...g,
    doors: [],
    passages: g.passages.map((p) => ({ ...p, door: null, traversable: true,
      evidence: { ...p.evidence, door: false } })),
    edges: g.edges.filter((e) => !doors.has(e.from) && !doors.has(e.to)),
  };
}

// The office twice, the copy `rise` metres higher with ids of its own and a floor of its own.
function twoStoreys(g, rise = 3) {
  const up = g.up || [0, 0, 1];
  const shift = up.map((u) => u * rise);
  // Ids of the copy: the same letter, the index plus 100 more than the layer has.
  const letters = { k: 'keyframes', w: 'walls', g: 'grounds', d: 'doors', q: 'passages', n: 'windows',
    r: 'rooms', f: 'floors' };
  const rename = (id) => `${id[0]}${Number(id.slice(1)) + g[letters[id[0]]].length + 100}`;
  const move = (p) => p.map((v, i) => v + shift[i]);
  const lift = (plane) => [...plane.slice(0, 3), plane[3] - plane.slice(0, 3).reduce((s, n, i) => s + n * shift[i], 0)];
  const upper = {
    keyframes: g.keyframes.map((k) => ({ ...k, id: rename(k.id), timestamp: k.timestamp + 1e5, position: move(k.position) })),
    walls: g.walls.map((w) => ({ ...w, id: rename(w.id), plane: lift(w.plane), segment: w.segment.map(move),
      bottom: w.bottom + rise, top: w.top + rise })),
    grounds: g.grounds.map((x) => ({ ...x, id: rename(x.id), plane: lift(x.plane), height: x.height + rise })),
    doors: g.doors.map((d) => ({ ...d, id: rename(d.id), centroid: move(d.centroid), plane: lift(d.plane),
      wall: d.wall && rename(d.wall) })),
    passages: g.passages.map((p) => ({ ...p, id: rename(p.id), centroid: move(p.centroid), wall: rename(p.wall),
      door: p.door && rename(p.door) })),
    windows: g.windows.map((n) => ({ ...n, id: rename(n.id), centroid: move(n.centroid), wall: rename(n.wall) })),
    rooms: g.rooms.map((r) => ({ ...r, id: rename(r.id) })),
    floors: g.floors.map((f) => ({ ...f, id: rename(f.id), height: f.height + rise })),
  };
  const out = { ...g };
  for (const layer of layers) out[layer] = [...g[layer], ...upper[layer]];
  out.edges = [...g.edges, ...g.edges.map((e) => ({ ...e, from: rename(e.from), to: rename(e.to) }))];
  return out;
}

/// Writes the three maps and their pages; returns the page of each.
export function makePages() {
  mkdirSync(outDir, { recursive: true });
  const office = JSON.parse(readFileSync(join(source, 'scene_graph.json'), 'utf8'));
  const graphs = {
    office: join(source, 'scene_graph.json'),
    'no-doors': write('no_doors_scene_graph.json', withoutDoors(office)),
    'two-storeys': write('two_storeys_scene_graph.json', twoStoreys(office)),
  };
  const pages = {};
  for (const [name, graph] of Object.entries(graphs)) {
    pages[name] = join(outDir, `${name}.html`);
    const extra = name === 'office' ? ['--trajectory', join(source, 'trajectory.txt')] : [];
    execFileSync(lintel, ['view', graph, '-o', pages[name], ...extra], { stdio: 'pipe' });
  }
  return pages;
}

function write(name, graph) {
  const file = join(outDir, name);
  writeFileSync(file, JSON.stringify(graph));
  return file;
}

/// The rooms and passages `lintel route` prints for a route, as ids: r0 q2 r2 q0 r3.
export function lintelRoute(graph, from, to) {
  const out = execFileSync(lintel, ['route', graph, '--from', from, '--to', to], { encoding: 'utf8' });
  const line = out.split('\n').find((l) => l.startsWith('route: ') && l.includes('->'));
  return line.slice('route: '.length).split(' -> ').map((step) => step.split(' ')[0]);
}
