// Placeholder: replaced by the real demo of SPEC topic 6.
import { defineDemo } from './types';

export default defineDemo({
  id: 'projection',
  title: 'Projections',
  part: 2,
  topics: [6],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
