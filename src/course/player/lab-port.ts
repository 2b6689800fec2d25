/**
 * The one door from the course player to the lab: `mount` of the library (src/lib) and its
 * types. Every other file of the player imports the lab from here, so that the shell's files
 * can move without touching the player.
 */
export { mount } from '../../lib/index';
export type { TaskResultJSON, VectorLabInstance, MountOptions } from '../../lib/types';
