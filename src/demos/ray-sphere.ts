// Placeholder: replaced by the real demo of SPEC topic 18, 19.
import { defineDemo } from './types';

export default defineDemo({
  id: 'ray-sphere',
  title: 'Ray–sphere intersection',
  part: 4,
  topics: [18, 19],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
