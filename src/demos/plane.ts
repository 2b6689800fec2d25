// Placeholder: replaced by the real demo of SPEC topic 10.
import { defineDemo } from './types';

export default defineDemo({
  id: 'plane',
  title: 'Planes',
  part: 3,
  topics: [10],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
