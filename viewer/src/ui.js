// The page around the 3D view: layer toggles, the node panel, the legend and the scale bar.
import { colours } from './colours.js';

const el = (tag, attributes = {}, ...children) => {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) {
    if (k === 'text') node.textContent = v;
    else node.setAttribute(k, v);
  }
  for (const child of children) node.append(child);
  return node;
};

// The layers of the scene graph (keyframes; building components; structural elements), each
// with the toggles of the objects it holds.
export const layerGroups = [
  { title: 'Keyframes', toggles: [['trajectory', 'Trajectory'], ['keyframes', 'Keyframe cameras']] },
  {
    title: 'Building components',
    toggles: [['walls', 'Walls'], ['points', 'Wall points (walls.ply)'], ['grounds', 'Grounds'],
      ['doors', 'Doors'], ['windows', 'Windows']],
  },
  {
    title: 'Structural elements',
    toggles: [['passages', 'Passages'], ['rooms', 'Rooms'], ['labels', 'Room labels']],
  },
];

/// Check boxes for the layers present, and for each relation of the graph (off at first).
export function buildLayerPanel(container, present, relations, onToggle) {
  for (const group of layerGroups) {
    const toggles = group.toggles.filter(([name]) => present[name]);
    if (!toggles.length) continue;
    const box = el('fieldset', {}, el('legend', { text: group.title }));
    for (const [name, label] of toggles) box.append(checkbox(`layer-${name}`, label, true, (on) => onToggle(name, on)));
    container.append(box);
  }
  if (relations.length) {
    const box = el('fieldset', {}, el('legend', { text: 'Relations (edges)' }));
    for (const [relation, count] of relations) {
      box.append(checkbox(`relation-${relation}`, `${relation} (${count})`, false,
        (on) => onToggle(`relation:${relation}`, on)));
    }
    container.append(box);
  }
}

/// One check box per storey (only when there are several), each hiding that storey's building
/// components and structure.
export function buildStoreyPanel(container, floors, onToggle) {
  const box = el('fieldset', {}, el('legend', { text: 'Storeys' }));
  for (const f of floors) {
    box.append(checkbox(`storey-${f.id}`, `${f.id} (${f.height.toFixed(2)} m)`, true,
      (on) => onToggle(`storey:${f.id}`, on)));
  }
  container.prepend(box);
}

function checkbox(id, label, checked, onChange) {
  const input = el('input', { type: 'checkbox', id });
  input.checked = checked;
  input.addEventListener('change', () => onChange(input.checked));
  return el('label', { for: id, class: 'toggle' }, input, ` ${label}`);
}

const shown = (value) => {
  if (typeof value === 'number') return Number.isInteger(value) ? String(value) : value.toFixed(3);
  if (Array.isArray(value)) {
    return value.length > 12 ? `[${value.length} items]` : `[${value.map(shown).join(', ')}]`;
  }
  if (value === null) return 'null';
  if (typeof value === 'object') return JSON.stringify(value);
  return String(value);
};

/// A node's id, kind, attributes and relations; a relation's other end is a link to it.
export function showNode(panel, node, edges, onSelect) {
  panel.replaceChildren();
  panel.append(el('h2', { id: 'info-title', text: `${node.id} · ${node.kind}` }));
  const table = el('table', { class: 'attributes' });
  for (const [key, value] of Object.entries(node.attributes)) {
    if (key === 'id') continue;
    table.append(el('tr', { 'data-key': key }, el('th', { text: key }), el('td', { text: shown(value) })));
  }
  panel.append(table);
  if (node.kind === 'room') panel.append(el('p', { class: 'hint', text: 'Click another room for the route to it.' }));
  const list = el('ul', { class: 'relations' });
  const limit = 200;
  for (const e of edges.slice(0, limit)) {
    const other = e.from === node.id ? e.to : e.from;
    const arrow = e.from === node.id ? '→' : '←';
    const link = el('a', { href: '#', 'data-id': other, text: other });
    link.addEventListener('click', (event) => { event.preventDefault(); onSelect(other); });
    list.append(el('li', {}, `${e.relation} ${arrow} `, link));
  }
  panel.append(el('h3', { text: `Relations (${edges.length})` }), list);
  if (edges.length > limit) panel.append(el('p', { class: 'hint', text: `first ${limit} shown` }));
}

/// The route between two rooms as lintel route printed it, or why there is none.
export function showRoute(panel, from, to, route, note) {
  const box = el('div', { id: 'route-info' });
  if (!route) {
    box.append(el('p', { text: `No route from ${from} to ${to} in this page: ${note}` }));
  } else if (!route.found) {
    const why = route.error ? route.error
      : route.through_closed_doors ? 'closed doors are in the way (lintel route --through-closed-doors)'
        : 'no passage joins them';
    box.append(el('p', { text: `No route from ${from} to ${to}: ${why}` }));
  } else {
    const steps = [route.rooms[0]];
    route.passages.forEach((p, i) => steps.push(p, route.rooms[i + 1]));
    box.append(el('h3', { text: `Route ${from} → ${to}` }),
      el('p', { class: 'route-steps', text: steps.join(' → ') }),
      el('p', { text: `${route.length.toFixed(2)} m along the path` }));
    if (route.metric === false) box.append(el('p', { class: 'hint route-note', text: note }));
  }
  panel.append(box);
}

/// The legend: what each colour means, as on floorplan.svg.
export function buildLegend(container, roomSwatch) {
  const rows = [
    [colours.wallFace, 'wall'], [colours.closedDoor, 'closed door'], [colours.openDoor, 'open door'],
    [colours.doorway, 'doorway (passage)'], [colours.archway, 'archway'], [colours.unknown, 'unknown opening'],
    [colours.blocked, 'not traversable'], [colours.windowFill, 'window'], [roomSwatch, 'room floor'],
    [colours.keyframe, 'keyframe camera'], [colours.trajectory, 'trajectory'], [colours.route, 'route'],
    [colours.relation, 'relation (edge)'],
  ];
  for (const [colour, text] of rows) {
    container.append(el('div', { class: 'legend-row' },
      el('span', { class: 'swatch', style: `background:${colour}` }), ` ${text}`));
  }
}

const niceLengths = [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200];

/// A scale bar of a round length, at most `maxPx` wide, for `metresPerPixel`.
export function updateScaleBar(container, metresPerPixel, maxPx = 140) {
  if (!(metresPerPixel > 0) || !Number.isFinite(metresPerPixel)) return;
  let length = niceLengths[0];
  for (const m of niceLengths) if (m / metresPerPixel <= maxPx) length = m;
  container.querySelector('.bar').style.width = `${Math.round(length / metresPerPixel)}px`;
  container.querySelector('.text').textContent = length < 1 ? `${length * 100} cm` : `${length} m`;
}
