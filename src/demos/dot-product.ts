// Placeholder: replaced by the real demo of SPEC topic 5.
import { defineDemo } from './types';

export default defineDemo({
  id: 'dot-product',
  title: 'The dot product',
  part: 2,
  topics: [5],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
