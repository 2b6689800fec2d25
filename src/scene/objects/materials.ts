/** Material helpers shared by the scene objects (each object still owns its materials). */
import { DoubleSide, MeshBasicMaterial, MeshStandardMaterial, FrontSide, BackSide, type Side } from 'three';

/**
 * `forceSinglePass` for the scene's translucent double-sided materials. three.js draws such a
 * material twice per frame, back faces then front faces, and flags the material changed before
 * each pass, so every frame rebuilt its program parameters and cache key twice (strings and
 * arrays for the collector: a third of what a drag allocated). Every double-sided material of
 * the scene is flat or screen-facing (planes, polygons, angle sectors, fat-line quads):
 * each triangle faces one way, so one pass draws it exactly once, as the two passes did.
 */
export const SINGLE_PASS = true;

/** A lit, opaque material for arrows, points and handles. */
export function solidMaterial(hex: number): MeshStandardMaterial {
  return new MeshStandardMaterial({ color: hex, roughness: 0.45, metalness: 0.05 });
}

/**
 * A translucent surface material (planes, spheres, solids): no depth writes, so what is behind
 * stays visible. Drawn in one pass (see {@link SINGLE_PASS}): the double-sided ones are flat
 * (planes, polygons), the closed ones get a back and a front material.
 */
export function surfaceMaterial(hex: number, opacity: number, side: Side = DoubleSide, lit = true): MeshStandardMaterial | MeshBasicMaterial {
  const common = {
    color: hex,
    transparent: true,
    opacity,
    side,
    forceSinglePass: SINGLE_PASS,
    depthWrite: false,
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
  };
  return lit ? new MeshStandardMaterial({ ...common, roughness: 0.7, metalness: 0 }) : new MeshBasicMaterial(common);
}

/** Sets colour and opacity of a material without allocating. */
export function restyle(m: MeshStandardMaterial | MeshBasicMaterial, hex: number, opacity = 1): void {
  if (m.color.getHex() !== hex) m.color.setHex(hex);
  const transparent = opacity < 1 || m.transparent;
  m.opacity = opacity;
  if (m.transparent !== transparent) {
    m.transparent = transparent;
    m.needsUpdate = true;
  }
}

export { FrontSide, BackSide };
