// Placeholder: replaced by the real demo of SPEC topic 8.
import { defineDemo } from './types';

export default defineDemo({
  id: 'matrix-transform',
  title: 'Matrix multiplication and transformations',
  part: 2,
  topics: [8],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
