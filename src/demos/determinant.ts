// Placeholder: replaced by the real demo of SPEC topic 3.
import { defineDemo } from './types';

export default defineDemo({
  id: 'determinant',
  title: 'Determinants: area and volume',
  part: 1,
  topics: [3],
  explanation: 'Coming soon.',
  dim: 2,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
