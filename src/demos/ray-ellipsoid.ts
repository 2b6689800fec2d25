// Placeholder: replaced by the real demo of SPEC topic 20.
import { defineDemo } from './types';

export default defineDemo({
  id: 'ray-ellipsoid',
  title: 'Ray–ellipsoid intersection',
  part: 4,
  topics: [20],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
