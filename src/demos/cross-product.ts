// Placeholder: replaced by the real demo of SPEC topic 7.
import { defineDemo } from './types';

export default defineDemo({
  id: 'cross-product',
  title: 'The cross product',
  part: 2,
  topics: [7],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
