// Placeholder: replaced by the real demo of SPEC topic 21.
import { defineDemo } from './types';

export default defineDemo({
  id: 'ray-plane',
  title: 'Ray–plane intersection',
  part: 4,
  topics: [21],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
