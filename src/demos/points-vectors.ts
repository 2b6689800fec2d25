// Placeholder: replaced by the real demo of SPEC topic 2.
import { defineDemo } from './types';

export default defineDemo({
  id: 'points-vectors',
  title: 'Points and vectors',
  part: 1,
  topics: [2],
  explanation: 'Coming soon.',
  dim: 2,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
