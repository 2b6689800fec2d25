// Placeholder: replaced by the real demo of SPEC topic 4.
import { defineDemo } from './types';

export default defineDemo({
  id: 'add-scale',
  title: 'Addition and scalar multiplication',
  part: 2,
  topics: [4],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
