/**
 * Convex polyhedra (SPEC topics 11, 16): `{ vertices, faces }`, each face a list of vertex
 * indices counter-clockwise seen from outside, so that every face normal below points out.
 */
import type { Polyhedron, Vec3, Built } from './types';
import { assertVec3 } from './validate';
import { isNegligible } from './tolerance';
import { degenerate, lengthUnchecked } from './vectors';
import { halfSpaceTest, polygonNormalUnchecked, type Containment } from './polygons';

/**
 * The outward normal of a face whose vertices run counter-clockwise seen from outside
 * (SPEC topic 11): `(p1 − p0) × (p2 − p1)` for a triangle, and in general the fan sum
 * `Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀)`, which points the same way and survives three collinear vertices.
 * Fewer than 3 vertices: `reason: 'too-few-vertices'`; zero area: `reason: 'collinear'`.
 */
export function faceOutwardNormal(face: readonly Vec3[]): Built<Vec3, 'too-few-vertices' | 'collinear'> {
  if (!Array.isArray(face)) throw new TypeError('faceOutwardNormal: face must be an array of 3D points');
  face.forEach((p, i) => assertVec3('faceOutwardNormal', `face[${i}]`, p));
  if (face.length < 3) return degenerate('too-few-vertices', 'a face needs at least 3 vertices');
  const { normal, scale } = polygonNormalUnchecked(face);
  if (scale === 0 || isNegligible(lengthUnchecked(normal), scale)) {
    return degenerate('collinear', 'the face has no area: its vertices lie on one line');
  }
  return { kind: 'ok', value: normal };
}

/** @internal Validates a polyhedron: finite 3D vertices, faces of valid indices. */
export function assertPolyhedron(fn: string, name: string, poly: Polyhedron): void {
  if (!poly || !Array.isArray(poly.vertices) || !Array.isArray(poly.faces)) {
    throw new TypeError(`${fn}: ${name} must be { vertices, faces }`);
  }
  poly.vertices.forEach((v, i) => assertVec3(fn, `${name}.vertices[${i}]`, v));
  poly.faces.forEach((f, i) => {
    if (!Array.isArray(f)) throw new TypeError(`${fn}: ${name}.faces[${i}] must be an array of vertex indices`);
    f.forEach((k, j) => {
      if (!Number.isInteger(k) || k < 0 || k >= poly.vertices.length) {
        throw new TypeError(`${fn}: ${name}.faces[${i}][${j}] = ${String(k)} is not a vertex index (0…${poly.vertices.length - 1})`);
      }
    });
  });
}

/** A face's outward normal and one of its vertices (its plane is `normal • P = normal • vertex`). */
export interface FacePlane {
  readonly normal: Vec3;
  readonly vertex: Vec3;
}

/**
 * The outward plane of every face, or the first degenerate face.
 * @internal
 */
export function facePlanes(poly: Polyhedron): Built<FacePlane[], 'too-few-vertices' | 'collinear'> {
  const planes: FacePlane[] = [];
  for (let i = 0; i < poly.faces.length; i++) {
    const pts = poly.faces[i].map((k) => poly.vertices[k]);
    const n = faceOutwardNormal(pts);
    if (n.kind !== 'ok') return degenerate(n.reason, `face ${i}: ${n.message}`);
    planes.push({ normal: n.value, vertex: pts[0] });
  }
  return { kind: 'ok', value: planes };
}

/**
 * Whether p lies inside a convex polyhedron (SPEC topic 16): inside iff `n(i) • p ≤ n(i) • p(i)`
 * for every face i, with outward normals n(i) and any vertex p(i) of face i. Points on the
 * boundary count as inside. A polyhedron with no faces, or a degenerate face, is reported.
 */
export function pointInConvexPolyhedron(
  p: Vec3,
  polyhedron: Polyhedron,
): Containment<'too-few-vertices' | 'collinear'> {
  assertVec3('pointInConvexPolyhedron', 'p', p);
  assertPolyhedron('pointInConvexPolyhedron', 'polyhedron', polyhedron);
  if (polyhedron.faces.length < 4) {
    return degenerate('too-few-vertices', 'a closed polyhedron needs at least 4 faces');
  }
  const planes = facePlanes(polyhedron);
  if (planes.kind !== 'ok') return planes;
  const tests = planes.value.map((f, i) => halfSpaceTest(i, f.normal, p, f.vertex));
  return { kind: tests.every((t) => t.passes) ? 'inside' : 'outside', tests };
}
