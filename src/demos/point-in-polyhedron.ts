// Placeholder: replaced by the real demo of SPEC topic 16.
import { defineDemo } from './types';

export default defineDemo({
  id: 'point-in-polyhedron',
  title: 'Point inside a convex polyhedron',
  part: 3,
  topics: [16],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
