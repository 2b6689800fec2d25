/**
 * The box (math coordinates) around what the drawables show, for "fit view". Infinite lines
 * count with their origin only; planes with their patch centre; the inset view is ignored.
 */
import { Box3, Vector3 } from 'three';
import type { Vec } from '../core/types';
import type { Drawable } from './drawables';
import { lift } from './vec';

const p = new Vector3();
const q = new Vector3();

function addPoint(box: Box3, v: Vec | undefined): void {
  if (v && lift(v, p)) box.expandByPoint(p);
}

function addOffset(box: Box3, base: Vec, offset: Vec): void {
  if (lift(base, p) && lift(offset, q)) box.expandByPoint(p.add(q));
}

/** Expands `box` by every drawable (and returns it). */
export function drawableBounds(drawables: readonly Drawable[], box = new Box3()): Box3 {
  for (const d of drawables) {
    if (!d) continue;
    switch (d.kind) {
      case 'arrow':
      case 'segment':
        addPoint(box, d.from);
        addPoint(box, d.to);
        break;
      case 'point':
      case 'label':
        addPoint(box, d.at);
        break;
      case 'line':
        addPoint(box, d.origin);
        addOffset(box, d.origin, d.direction);
        break;
      case 'polygon':
        for (const v of d.vertices) addPoint(box, v);
        break;
      case 'polyhedron':
        for (const v of d.vertices) addPoint(box, v);
        break;
      case 'plane': {
        if (!lift(d.normal, q) || q.lengthSq() < 1e-20 || !Number.isFinite(d.d)) break;
        if (d.center) lift(d.center, p);
        else p.set(0, 0, 0);
        const nn = q.lengthSq();
        p.addScaledVector(q, -(q.dot(p) - d.d) / nn);
        if (!Number.isFinite(p.x + p.y + p.z)) break;
        const h = (d.size ?? 6) / 2;
        box.expandByPoint(q.copy(p).addScalar(h * 0.7));
        box.expandByPoint(p.addScalar(-h * 0.7));
        break;
      }
      case 'sphere':
        if (lift(d.center, p) && Number.isFinite(d.radius)) {
          box.expandByPoint(q.copy(p).addScalar(Math.abs(d.radius)));
          box.expandByPoint(p.addScalar(-Math.abs(d.radius)));
        }
        break;
      case 'ellipsoid':
        if (lift(d.center, p) && lift(d.radii, q)) {
          q.set(Math.abs(q.x), Math.abs(q.y), Math.abs(q.z));
          box.expandByPoint(p.clone().add(q));
          box.expandByPoint(p.sub(q));
        }
        break;
      case 'parallelepiped':
        addPoint(box, d.origin);
        addOffset(box, d.origin, d.u);
        addOffset(box, d.origin, d.v);
        addOffset(box, d.origin, d.w);
        if (lift(d.origin, p) && lift(d.u, q)) {
          const r = new Vector3();
          const s = new Vector3();
          if (lift(d.v, r) && lift(d.w, s)) box.expandByPoint(p.add(q).add(r).add(s));
        }
        break;
      case 'right-angle':
      case 'angle':
        addPoint(box, d.at);
        break;
      case 'axes':
        addPoint(box, d.origin);
        addOffset(box, d.origin, d.x);
        addOffset(box, d.origin, d.y);
        addOffset(box, d.origin, d.z);
        break;
      default:
        break;
    }
  }
  return box;
}
