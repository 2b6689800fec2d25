/**
 * Geometries shared by every object of one view (unit sphere, cone, cylinder, square…).
 * Objects scale and orient them with their matrices, so a drag allocates nothing; they are
 * disposed with the view, never by an object, so renderer.info.memory stays flat.
 */
import {
  BufferGeometry, ConeGeometry, CylinderGeometry, EdgesGeometry, Float32BufferAttribute,
  PlaneGeometry, SphereGeometry, Vector2,
} from 'three';

export class SharedResources {
  /** Unit sphere (radius 1). */
  readonly sphere = new SphereGeometry(1, 48, 32);
  /** Low-poly sphere for points and handles. */
  readonly smallSphere = new SphereGeometry(1, 20, 14);
  /** Latitude/longitude lines of the unit sphere (for the outline of spheres and ellipsoids). */
  readonly sphereWire: BufferGeometry = makeSphereWire();
  /** Unit cone along +y, base at y = 0, tip at y = 1. */
  readonly cone = new ConeGeometry(1, 1, 24, 1).translate(0, 0.5, 0);
  /** Unit cylinder along +y from y = 0 to y = 1. */
  readonly cylinder = new CylinderGeometry(1, 1, 1, 16, 1, true).translate(0, 0.5, 0);
  /** Unit square in the xy plane, centred at the origin (side 1). */
  readonly square = new PlaneGeometry(1, 1);
  /** Its edges. */
  readonly squareEdges = new EdgesGeometry(new PlaneGeometry(1, 1));
  /** The size in device pixels that fat lines are drawn for (shared by every LineMaterial). */
  readonly lineResolution = new Vector2(1, 1);

  dispose(): void {
    for (const g of [this.sphere, this.smallSphere, this.sphereWire, this.cone, this.cylinder, this.square, this.squareEdges]) g.dispose();
  }
}

function makeSphereWire(): BufferGeometry {
  const pts: number[] = [];
  const seg = 64;
  // 3 great circles (one per coordinate plane) + 2 latitude circles.
  const circle = (f: (a: number) => [number, number, number]) => {
    for (let i = 0; i < seg; i++) {
      pts.push(...f((i / seg) * Math.PI * 2), ...f(((i + 1) / seg) * Math.PI * 2));
    }
  };
  circle((a) => [Math.cos(a), Math.sin(a), 0]);
  circle((a) => [Math.cos(a), 0, Math.sin(a)]);
  circle((a) => [0, Math.cos(a), Math.sin(a)]);
  for (const y of [-0.5, 0.5]) {
    const r = Math.sqrt(1 - y * y);
    circle((a) => [r * Math.cos(a), y, r * Math.sin(a)]);
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(pts, 3));
  return g;
}
