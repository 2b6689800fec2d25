// Placeholder: replaced by the real demo of SPEC topic 15.
import { defineDemo } from './types';

export default defineDemo({
  id: 'point-in-polygon',
  title: 'Point inside a convex polygon',
  part: 3,
  topics: [15],
  explanation: 'Coming soon.',
  dim: 2,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
