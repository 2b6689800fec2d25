// Placeholder: replaced by the real demo of SPEC topic 12.
import { defineDemo } from './types';

export default defineDemo({
  id: 'viewer-axes',
  title: 'Viewer coordinate axes',
  part: 3,
  topics: [12],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
