// What the page draws each thing in. Fieryness is RCRS's 0..8 (rcrs-model.md, score); the
// browser test holds its own copy of FIERYNESS so that a wrong mapping here fails it.
export const FIERYNESS = [
  { colour: '#d8d2c4', name: 'unburnt' },
  { colour: '#ffd54f', name: 'heating' },
  { colour: '#fb8c00', name: 'burning' },
  { colour: '#d50000', name: 'inferno' },
  { colour: '#4fc3f7', name: 'water damaged' },
  { colour: '#a5d6a7', name: 'put out, slight damage' },
  { colour: '#43a047', name: 'put out, moderate damage' },
  { colour: '#1b5e20', name: 'put out, severe damage' },
  { colour: '#263238', name: 'burnt out' },
];
export const ROAD = '#b0b0b0';
export const CLOSED_ROAD = '#8e24aa';
export const MISSION = '#c2185b';
export const OTHER_PLAN = '#37474f';
// Where a fire started, by cause (the record's ignition.cause); spread is not marked, it is most fires.
export const IGNITION = { scenario: '#000000', random: '#ff6f00', gas_station: '#d500f9' };
// Brigade dots go from empty (white) to a full tank (deep blue).
export const WATER_EMPTY = [255, 255, 255];
export const WATER_FULL = [13, 71, 161];

export function waterColour(fraction) {
  const f = Math.max(0, Math.min(1, fraction));
  const c = WATER_EMPTY.map((e, i) => Math.round(e + (WATER_FULL[i] - e) * f));
  return `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
}
