// Placeholder: replaced by the real demo of SPEC topic 14.
import { defineDemo } from './types';

export default defineDemo({
  id: 'distance-point-plane',
  title: 'Distance from a point to a plane',
  part: 3,
  topics: [14],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
