// Placeholder: replaced by the real demo of SPEC topic 13.
import { defineDemo } from './types';

export default defineDemo({
  id: 'distance-point-line',
  title: 'Distance from a point to a line',
  part: 3,
  topics: [13],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
