/**
 * What the drawables show, for "fit view": as spheres (a point is a sphere of radius 0) in math
 * coordinates — {@link drawableSpheres}, which the view frames exactly — and as a box around
 * them ({@link drawableBounds}). Infinite lines count with their origin and one direction step;
 * a plane with its patch's middle part (its centre and points 70 % of the way to the middle of
 * each edge, in the plane); a drawable marked `frame: false` (a backdrop) and the inset view not
 * at all. Those marked `frame: 'in-view'` are visited apart (the view keeps them in view without
 * zooming to them).
 */
import { Box3, Vector3 } from 'three';
import type { Vec } from '../../core/types';
import type { Drawable } from '../drawables';
import { lift, perpendicular } from '../vec';

/** Receives one sphere: centre (math coordinates) and radius (0 for a point). */
export type SphereVisitor = (x: number, y: number, z: number, r: number) => void;

/** A plane patch counts out to this share of its half-size (its corners are seldom what matters). */
const PLANE_SHARE = 0.7;

const p = new Vector3();
const q = new Vector3();
const e1 = new Vector3();
const e2 = new Vector3();

/** Visits every sphere of every framed drawable — of those marked `frame: 'in-view'` with `inView`, of the others without. */
export function drawableSpheres(drawables: readonly Drawable[], visit: SphereVisitor, inView = false): void {
  const point = (v: Vec | undefined) => {
    if (v && lift(v, p)) visit(p.x, p.y, p.z, 0);
  };
  const offset = (base: Vec, by: Vec) => {
    if (lift(base, p) && lift(by, q)) visit(p.x + q.x, p.y + q.y, p.z + q.z, 0);
  };
  for (const d of drawables) {
    if (!d || d.frame === false || (d.frame === 'in-view') !== inView) continue;
    switch (d.kind) {
      case 'arrow':
      case 'segment':
        point(d.from);
        point(d.to);
        break;
      case 'point':
      case 'label':
      case 'right-angle':
      case 'angle':
        point(d.at);
        break;
      case 'line':
        point(d.origin);
        offset(d.origin, d.direction);
        break;
      case 'polygon':
      case 'polyhedron':
        if (Array.isArray(d.vertices)) for (const v of d.vertices) point(v);
        break;
      case 'plane': {
        if (!lift(d.normal, q) || q.lengthSq() < 1e-20 || !Number.isFinite(d.d)) break;
        if (d.center) lift(d.center, p);
        else p.set(0, 0, 0);
        const nn = q.lengthSq();
        p.addScaledVector(q, -(q.dot(p) - d.d) / nn);
        if (!Number.isFinite(p.x + p.y + p.z)) break;
        // Two directions in the plane (as objects/plane.ts lays the patch out, up to a turn).
        q.normalize();
        perpendicular(q, e1);
        e2.crossVectors(q, e1);
        const h = (PLANE_SHARE * (d.size ?? 6)) / 2;
        visit(p.x, p.y, p.z, 0);
        for (const s of [1, -1]) {
          visit(p.x + s * h * e1.x, p.y + s * h * e1.y, p.z + s * h * e1.z, 0);
          visit(p.x + s * h * e2.x, p.y + s * h * e2.y, p.z + s * h * e2.z, 0);
        }
        break;
      }
      case 'sphere':
        if (lift(d.center, p) && Number.isFinite(d.radius)) visit(p.x, p.y, p.z, Math.abs(d.radius));
        break;
      case 'ellipsoid':
        if (lift(d.center, p) && lift(d.radii, q)) visit(p.x, p.y, p.z, Math.max(Math.abs(q.x), Math.abs(q.y), Math.abs(q.z)));
        break;
      case 'parallelepiped': {
        if (!lift(d.origin, p) || !lift(d.u, q) || !lift(d.v, e1) || !lift(d.w, e2)) break;
        for (let k = 0; k < 8; k++) {
          const x = p.x + (k & 1 ? q.x : 0) + (k & 2 ? e1.x : 0) + (k & 4 ? e2.x : 0);
          const y = p.y + (k & 1 ? q.y : 0) + (k & 2 ? e1.y : 0) + (k & 4 ? e2.y : 0);
          const z = p.z + (k & 1 ? q.z : 0) + (k & 2 ? e1.z : 0) + (k & 4 ? e2.z : 0);
          visit(x, y, z, 0);
        }
        break;
      }
      case 'axes':
        point(d.origin);
        offset(d.origin, d.x);
        offset(d.origin, d.y);
        offset(d.origin, d.z);
        break;
      default:
        break;
    }
  }
}

/** Expands `box` by every framed drawable's spheres, those only kept in view included (and returns it). */
export function drawableBounds(drawables: readonly Drawable[], box = new Box3()): Box3 {
  const v = new Vector3();
  const add: SphereVisitor = (x, y, z, r) => {
    box.expandByPoint(v.set(x - r, y - r, z - r));
    box.expandByPoint(v.set(x + r, y + r, z + r));
  };
  drawableSpheres(drawables, add);
  drawableSpheres(drawables, add, true);
  return box;
}
