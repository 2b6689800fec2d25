// Placeholder: replaced by the real demo of SPEC topic 11.
import { defineDemo } from './types';

export default defineDemo({
  id: 'outward-normals',
  title: 'Outward-pointing normals',
  part: 3,
  topics: [11],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
