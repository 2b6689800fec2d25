// Placeholder: replaced by the real demo of SPEC topic 22.
import { defineDemo } from './types';

export default defineDemo({
  id: 'ray-polygon',
  title: 'Ray–polygon intersection',
  part: 4,
  topics: [22],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
