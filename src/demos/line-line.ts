// Placeholder: replaced by the real demo of SPEC topic 23.
import { defineDemo } from './types';

export default defineDemo({
  id: 'line-line',
  title: 'Two lines in a plane',
  part: 4,
  topics: [23],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
