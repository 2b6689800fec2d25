/** The library's public types (src/surfaces/types.ts): what mount, <vector-lab> and embed.html's messages take and give. */
export type * from '../surfaces/types';
