// Placeholder: replaced by the real demo of SPEC topic 24.
import { defineDemo } from './types';

export default defineDemo({
  id: 'ray-polyhedron',
  title: 'Ray–convex polyhedron intersection',
  part: 4,
  topics: [24],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
