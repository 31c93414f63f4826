// The colours of floorplan.svg (src/lintel/io/floorplan_svg.cpp, docs/floorplan_svg.md), so the
// 3D view and the floor plan read the same: openings by hue, red always means "cannot pass".
export const colours = {
  wall: '#3b3b3b',
  wallFace: '#b9b4aa',
  ground: '#eae8e3',
  window: '#3a8fd0',
  windowFill: '#dcefff',
  doorway: '#2e9e44',
  archway: '#0f8b8d',
  unknown: '#f08c00',
  blocked: '#d62728',
  closedDoor: '#d62728',
  openDoor: '#8c510a',
  trajectory: '#8a8a8a',
  keyframe: '#5a5a9a',
  route: '#c2187a',
  selection: '#ffd400',
  relation: '#6c6cff',
};

// ColorBrewer Set3 mixed 3:1 with white, as the floor plan's rooms.
export const roomPalette = ['#aaded5', '#ffffc6', '#cecbe3', '#a0c4de', '#fec789', '#c6e68e',
  '#fddaec', '#e2e2e2', '#cda0ce', '#d9f0d4', '#fff293', '#fca095'];

export function passageColour(passage) {
  if (passage.kind === 'archway') return colours.archway;
  if (passage.kind === 'doorway') return colours.doorway;
  return colours.unknown;
}

export function doorColour(door) {
  return door.state === 'open' ? colours.openDoor : colours.closedDoor;
}
