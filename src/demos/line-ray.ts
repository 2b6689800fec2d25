// Placeholder: replaced by the real demo of SPEC topic 9.
import { defineDemo } from './types';

export default defineDemo({
  id: 'line-ray',
  title: 'Lines and rays',
  part: 3,
  topics: [9],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
