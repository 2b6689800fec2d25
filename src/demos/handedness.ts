// Placeholder: replaced by the real demo of SPEC topic 1.
import { defineDemo } from './types';

export default defineDemo({
  id: 'handedness',
  title: 'Coordinate systems and handedness',
  part: 1,
  topics: [1],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
