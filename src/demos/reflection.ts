// Placeholder: replaced by the real demo of SPEC topic 17.
import { defineDemo } from './types';

export default defineDemo({
  id: 'reflection',
  title: 'Reflection rays',
  part: 3,
  topics: [17],
  explanation: 'Coming soon.',
  dim: 3,
  inputs: [],
  compute: () => null,
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
});
