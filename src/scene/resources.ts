/**
 * Geometries shared by every object of one view (unit sphere, cone, cylinder, square…).
 * Objects scale and orient them with their matrices, so a drag allocates nothing; they are
 * disposed with the view, never by an object, so renderer.info.memory stays flat.
 *
 * Also the view's shader-program keepers: objects hand their materials to {@link retire}
 * instead of disposing them. three.js deletes a shader program when the last material using it
 * is disposed, so without keepers every demo switch recompiled the programs the next demo
 * needs (~0.1–0.7 s per switch in software GL). One rendered material per kind of program is
 * kept (a bounded set, at most {@link MAX_KEEPERS}); every other one is disposed at once.
 */
import {
  BufferGeometry, ConeGeometry, CylinderGeometry, EdgesGeometry, Float32BufferAttribute,
  PlaneGeometry, SphereGeometry, Vector2, type Material,
} from 'three';

export const MAX_KEEPERS = 48;

/** What decides a material's shader program among the materials the scene objects make. */
function programKey(m: Material): string {
  const x = m as Material & { vertexColors?: boolean; dashed?: boolean; worldUnits?: boolean; flatShading?: boolean };
  return `${m.type}|${m.side}|${m.transparent}|${x.vertexColors ?? ''}|${x.dashed ?? ''}|${x.worldUnits ?? ''}|${x.flatShading ?? ''}|${m.alphaTest > 0}`;
}

/** True once a renderer has used the material (three.js then listens to its dispose event). */
function rendered(m: Material): boolean {
  const listeners = (m as unknown as { _listeners?: Record<string, unknown[] | undefined> })._listeners;
  return (listeners?.dispose?.length ?? 0) > 0;
}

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

  private readonly keepers = new Map<string, Material>();

  /**
   * Disposes a material an object no longer needs — unless it is the first rendered one of its
   * kind, which is kept (undisposed, unused) so its shader program stays compiled for the next
   * object or demo that needs the same program.
   */
  retire(m: Material): void {
    const key = programKey(m);
    if (!this.keepers.has(key) && this.keepers.size < MAX_KEEPERS && rendered(m)) this.keepers.set(key, m);
    else m.dispose();
  }

  /** How many materials are kept for their programs. */
  get keptMaterials(): number {
    return this.keepers.size;
  }

  dispose(): void {
    for (const g of [this.sphere, this.smallSphere, this.sphereWire, this.cone, this.cylinder, this.square, this.squareEdges]) g.dispose();
    for (const m of this.keepers.values()) m.dispose();
    this.keepers.clear();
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
