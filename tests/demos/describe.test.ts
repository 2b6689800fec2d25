// Each demo's text alternative (describe), for its default state and its preset: the sentences
// are written by hand from the notes' numbers — they are the spec. The generic properties (never
// throws, no noise) are in all-demos.test.ts.
import { beforeAll, describe, expect, it } from 'vitest';
import { demos, findDemo } from '../../src/demos/registry';
import type { DemoDefinition, DemoState } from '../../src/demos/types';
import { defaults, presetOf } from './arbitraries';
import { loadDemoCodes } from '../../src/demos/load';

// The full result of every demo (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));

function describeState(demo: DemoDefinition<unknown>, state: DemoState): string {
  return demo.describe!(state, demo.compute(state));
}

const SENTENCES: Readonly<Record<string, { readonly default: string; readonly preset: string }>> = {
  handedness: {
    default: 'Your frame x′ = ⟨0.8, 0, −0.6⟩, y′ = ⟨0.168, 0.96, 0.224⟩, z′ = ⟨0.576, −0.28, 0.768⟩ is right-handed (det = 1), like the fixed frame x, y, z, so a turn can lay it onto the fixed one.',
    preset: 'Your frame x′ = ⟨1, 0, 0⟩, y′ = ⟨0, 1, 0⟩, z′ = ⟨0, 0, −1⟩ is mirrored and left-handed (det = −1), while the fixed frame x, y, z is right-handed: no turn can lay one onto the other, only a mirror.',
  },
  'points-vectors': {
    default: 'The point (2, 3) is shown with the vector v = ⟨2, 3⟩ of length √13 ≈ 3.606, drawn from the origin and from three other start points. The vector from P (1, −1) to Q (4, 3) is Q − P = ⟨3, 4⟩ of length 5; its unit vector is u = ⟨0.6, 0.8⟩.',
    preset: 'The point (2, 3) is shown with the vector v = ⟨2, 3⟩ of length √13 ≈ 3.606, drawn from the origin and from three other start points. The vector from P (1, −1) to Q (3, 2) is Q − P = ⟨2, 3⟩, the same vector as v, of length √13 ≈ 3.606; its unit vector is u = ⟨0.555, 0.832⟩.',
  },
  determinant: {
    default: 'In the plane, u = ⟨3, 1⟩ and v = ⟨1, 2⟩ span a parallelogram of area 5. det [u; v] = 5 is positive: v turns counter-clockwise from u.',
    preset: 'In the plane, u = ⟨4, 2⟩ and v = ⟨5, 3⟩ span a parallelogram of area 2. det [u; v] = 2 is positive: v turns counter-clockwise from u.',
  },
  'add-scale': {
    default: 'Walking A = ⟨2, 1, 0⟩ and then B = ⟨1, 1.5, 1⟩ 2 times, tip to tail, ends at A + 2B = ⟨4, 4, 2⟩, with 2B = ⟨2, 3, 2⟩. A and B are not parallel: no number c gives A = cB.',
    preset: 'Walking A = ⟨2, 4, −1⟩ and then B = ⟨5, 1, 6⟩ once, tip to tail, ends at A + B = ⟨7, 5, 5⟩. A and B are not parallel: no number c gives A = cB.',
  },
  'dot-product': {
    default: 'u = ⟨3, 1, 0⟩ and v = ⟨1, 2, 2⟩ have u • v = 5 > 0: the angle between them is acute, θ = 58.194° (cos θ = 0.527).',
    preset: 'u = ⟨1, 2, 3⟩ and v = ⟨4, 5, 6⟩ have u • v = 32 > 0: the angle between them is acute, θ = 12.933° (cos θ = 0.975).',
  },
  projection: {
    default: 'B = ⟨1, 3, 3⟩ projected onto A = ⟨4, 0, 2⟩ is p = 0.5 A = ⟨2, 0, 1⟩. The rest, r = B − p = ⟨−1, 3, 2⟩, is at right angles to A, and p + r = B.',
    preset: 'B = ⟨−3, 1, −2⟩ projected onto A = ⟨2, 1, 0⟩ is p = −1 A = ⟨−2, −1, 0⟩; A • B = −5 < 0, so p points against A. The rest, r = B − p = ⟨−1, 2, −2⟩, is at right angles to A, and p + r = B.',
  },
  'cross-product': {
    default: 'For a = ⟨2, 0, 1⟩ and b = ⟨1, 1, −1⟩, a × b = ⟨−1, 3, 2⟩: at right angles to both, pointing by the right-hand rule from a to b. Its length √14 ≈ 3.742 is the area of the parallelogram of a and b.',
    preset: 'For a = ⟨0, 1, 0⟩ and b = ⟨1, 0, 1⟩, a × b = ⟨1, 0, −1⟩: at right angles to both, pointing by the right-hand rule from a to b. Its length √2 ≈ 1.414 is the area of the parallelogram of a and b.',
  },
  'matrix-transform': {
    default: 'First T1, a turn of 90° about z, then T2, a translation by 2 along x: the point x (1.6, 2.5, 0) goes to x T1 T2 = (−0.5, 1.6, 0), while the other order gives x T2 T1 = (−2.5, 3.6, 0): T1 T2 ≠ T2 T1, the order matters.',
    preset: 'First T1, a turn of 90° about x, then T2, a turn of 90° about y: the point x (1.6, 2.5, 0) goes to x T1 T2 = (2.5, 0, −1.6), while the other order gives x T2 T1 = (0, 1.6, 2.5): T1 T2 ≠ T2 T1, the order matters.',
  },
  'line-ray': {
    default: 'The line through P (−2, −1, 1) and Q (1, 1, −1) runs along v = Q − P = ⟨3, 2, −2⟩. At t = 1.5 it reaches p = P + t v = (2.5, 2, −2).',
    preset: 'The line through P (2, 1, 3) and Q (4, 0, 5) runs along v = Q − P = ⟨2, −1, 2⟩. At t = 2 it reaches p = P + t v = (6, −1, 7) (the notes misprint it as ⟨4, −1, 7⟩).',
  },
  plane: {
    default: 'The plane through P1 (2, 0, 0), P2 (0, 2, 0) and P3 (0, 0, 2) has the normal N = (P2 − P1) × (P3 − P1) = ⟨4, 4, 4⟩ and the equation x + y + z = 2.',
    preset: "The plane through P1 (1, 1, 1), P2 (1, 0, 1) and P3 (2, 1, 2) has the normal N = (P2 − P1) × (P3 − P1) = ⟨−1, 0, 1⟩ (the notes cross (P1 − P2) × (P3 − P1) = ⟨1, 0, −1⟩, which is −N: the same plane) and the equation x − z = 0.",
  },
  'outward-normals': {
    default: 'The tetrahedron V0…V3 has det[V1 − V0; V2 − V0; V3 − V0] = 8 > 0: its faces run counter-clockwise seen from outside, so all four face normals (p1 − p0) × (p2 − p1) point outward. The polygon p0…p3 has the normal N = ⟨−5, 0, 10⟩; each edge normal n(i) = e(i) × N lies in its plane and points away from it.',
    preset: 'The tetrahedron V0…V3 is turned inside out (det[V1 − V0; V2 − V0; V3 − V0] = −6 < 0): its faces run clockwise seen from outside, so all four face normals (p1 − p0) × (p2 − p1) point inward.',
  },
  'viewer-axes': {
    default: "The viewer at the eye (3, 2, 2) looks at (0, 0, −4): Vz = lookat − eye = ⟨−3, −2, −6⟩, Vx = Vz × up = ⟨6, 0, −3⟩ to the viewer's right, and Vy = Vx × Vz = ⟨−6, 45, −12⟩ the viewer's up. The frame is left-handed (det[Vx; Vy; Vz] = −2205 < 0); the inset shows what this camera sees of the cube, the tetrahedron and the sphere.",
    preset: "The viewer at the eye (0, 0, 0) looks at (0, 0, −1): Vz = lookat − eye = ⟨0, 0, −1⟩, Vx = Vz × up = ⟨1, 0, 0⟩ to the viewer's right, and Vy = Vx × Vz = ⟨0, 1, 0⟩ the viewer's up. The frame is left-handed (det[Vx; Vy; Vz] = −1 < 0); the inset shows what this camera sees of the cube, the tetrahedron and the sphere.",
  },
  'distance-point-line': {
    default: 'The point p (1, 2, 1) is 1.528 from the line through P1 (−2, −1, 0) along v = ⟨2, 1, 1⟩: the parallelogram of v and w = p − P1 = ⟨3, 3, 1⟩ has area |v × w| = √14 ≈ 3.742, and dividing by its base |v| = √6 ≈ 2.449 gives that height. The foot of the perpendicular is (1.333, 0.667, 1.667), at t = 1.667.',
    preset: 'The point p (1, 3, 0) is 3 from the line through P1 (0, 0, 0) along v = ⟨2, 0, 0⟩: the parallelogram of v and w = p − P1 = ⟨1, 3, 0⟩ has area |v × w| = 6, and dividing by its base |v| = 2 gives that height. The foot of the perpendicular is (1, 0, 0), at t = 0.5.',
  },
  'distance-point-plane': {
    default: 'The point p (2, 3, 2) is 3.13 from the plane x + 2y = 1 (through a (1, 0, 1), normal N = ⟨1, 2, 0⟩), on the side N points to: (N • p − D) / |N| = 7 / √5 = 3.13. Its nearest point of the plane is (0.6, 0.2, 2).',
    preset: 'The point p (2, 3, 4) is 5 from the plane x + 2y + 2z = 1 (through a (1, 0, 0), normal N = ⟨1, 2, 2⟩), on the side N points to: (N • p − D) / |N| = 15 / 3 = 5. Its nearest point of the plane is (0.333, −0.333, 0.667).',
  },
  'point-in-polygon': {
    default: 'The point p (0.5, 0.5) is inside the pentagon P0…P4: it is on the inner side of all five edges, n(i) • p ≤ n(i) • P(i) with n(i) = e(i) × N and N = e(0) × e(1) = ⟨0, 0, 11⟩.',
    preset: 'The point p (3, −1) is outside the pentagon P0…P4: it fails the test of edge 0 (n(0) • p = 110 > n(0) • P0 = 88) and passes the other four, with n(i) = e(i) × N and N = e(0) × e(1) = ⟨0, 0, 11⟩.',
  },
  'point-in-polyhedron': {
    default: 'The point p (2.2, 0.5, 0.3) is outside the cube (centre C (0, 0, 0), scaled by s = 1.5): it fails the test of face 1 (n(1) • p = 39.6 > n(1) • p(1) = 27) and passes the other five.',
    preset: 'The point p (2, 2, 2) is outside the cube (centre C (0, 0, 0), scaled by s = 1.5): it fails the tests of faces 1, 3, 5 and passes the other three.',
  },
  reflection: {
    default: 'The light direction L = ⟨−2, 2, 1⟩ at a surface with normal N = ⟨0, 1.5, 0⟩ reflects to R = 2p − L = ⟨2, 2, −1⟩, with p = proj_N L = ⟨0, 2, 0⟩. R has the length of L, 3, at 48.19° to N on either side.',
    preset: 'The light direction L = ⟨0, 2, 0⟩ at a surface with normal N = ⟨2, 2, 0⟩ reflects to R = 2p − L = ⟨2, 0, 0⟩, with p = proj_N L = ⟨1, 1, 0⟩. R has the length of L, 2, at 45° to N on either side.',
  },
  'ray-sphere': {
    default: 'The ray from P0 (−4, 3, 0) along v = ⟨2, 0, 0⟩ enters the sphere of centre C (1, 0, 0) and radius 5 at t = 0.5, P = (−3, 3, 0), and leaves at t = 4.5.',
    preset: "The sphere of centre C (1, 0, 0) and radius 5 lies behind the ray from P0 (−6, 3, 0) along v = ⟨−1, 0, 0⟩: both roots, t = −11 and t = −3, are negative, so there is no hit. The notes' version with the unsigned |R| wrongly reports a hit at t = 3.",
  },
  'ray-ellipsoid': {
    default: 'The ray from P0 (−3, 1.2, 0.72) along v = ⟨3, 0, 0⟩ enters the ellipsoid of centre C (1, 0, 0) and half-axes a = 2, b = 2.5, c = 2 at t = 0.8, P = (−0.6, 1.2, 0.72), and leaves at t = 1.867.',
    preset: 'The ray from P0 (−3, 1.2, 0.72) along v = ⟨3, 0, 0⟩ enters the ellipsoid of centre C (1, 0, 0) and half-axes a = 2, b = 2.5, c = 2 at t = 0.8, P = (−0.6, 1.2, 0.72), and leaves at t = 1.867. Scaled by M = diag(1/a, 1/b, 1/c), the ray P1 + t v1 from P1 (−2, 0.48, 0.36) meets the unit sphere at the same t.',
  },
  'ray-plane': {
    default: 'The ray from P0 (−2, −1, 4) along v = ⟨1, 0.5, −1⟩ meets the plane x + 2z = 2 (through Q (0, 0, 1), normal N = ⟨1, 0, 2⟩) at t = (D − N • P0) / (N • v) = 4, P = (2, 1, 0).',
    preset: "The plane x + 2z = 2 (through Q (0, 0, 1), normal N = ⟨1, 0, 2⟩) lies behind the ray from P0 (−2, −1, 4) along v = ⟨−1, −0.5, 1⟩: t = (D − N • P0) / (N • v) = −4 < 0, so there is no hit; the ray's line crosses it at (2, 1, 0).",
  },
  'ray-polygon': {
    default: 'The ray from P0 (0.5, 0.5, 5) along v = ⟨−0.25, 0.25, −2⟩ meets the plane of the quadrilateral p0 p1 p2 p3 at t = 2.188, P = (−0.047, 1.047, 0.625), which is on the inner side of all four edges: a hit.',
    preset: 'The ray from P0 (−5, 0.5, 0) along v = ⟨2, 0.5, 0⟩ lies in the plane of the quadrilateral p0 p1 p2 p3 (N • v = 0, N • P0 = D), so it is crossed with each edge instead: it first reaches the polygon at t = 1.5, P = (−2, 1.25, 0).',
  },
  'line-line': {
    default: 'The ray P0 + t v0 from (−3, −1, −1.5) along ⟨2, 1, 1⟩ and the line P1 + s v1 from (2, −2, 1) along ⟨−1, 2, −0.5⟩ meet at P = (0.6, 0.8, 0.3), where t = 1.8 and s = 1.4.',
    preset: 'The line P0 + t v0 from (−3, −1, 0) along ⟨2, 1, 0⟩ and the line P1 + s v1 from (2, −2, 1.5) along ⟨−1, 2, 0⟩ are skew: not in one plane, so they never meet; they pass 1.5 apart.',
  },
  'ray-polyhedron': {
    default: 'The ray from P0 (−5, 1, 2) along v = ⟨2, −0.2, −0.6⟩ enters the cube (centre C (0, 0, 0), size 1.5) through the front face 0 at t = 1.75, P = (−1.5, 0.65, 0.95), and leaves it at t = 3.25.',
    preset: 'The ray from P0 (0.5, 0.5, 0) along v = ⟨0.5, 0.25, 0.125⟩ starts inside the cube (centre C (0, 0, 0), size 1.5) and leaves it through face 1 at t = 2, P = (1.5, 1, 0.25); the face plane where its line enters lies behind P0, at t = −4.',
  },
  'ray-tracer': {
    default: 'The camera at the eye (0, 2.2, 7.5) looks at (0, 0.8, 0); the picked pixel (380, 245) is RGB (70, 89, 145). Its primary ray hits the mirror sphere at t = 8.428, P = (0.88, 0.575, −0.77), where light L1 is seen and light L2 is blocked by the blue cube; reflection 1 hits the blue cube at t = 0.309, P = (1.146, 0.494, −0.631), where light L1 is seen and light L2 is behind the surface; reflection 2 hits the ground plane at t = 1.897, P = (1.39, 0, 1.195), where light L1 is seen and light L2 is blocked by the green ellipsoid. The traced image (640 × 480, depth 2, secondary rays offset off the surface) shows the whole scene.',
    preset: 'The camera at the eye (0, 2.2, 7.5) looks at (0, 0.8, 0); the picked pixel (238, 189) is RGB (33, 8, 7). Its primary ray hits the red sphere at t = 6.796, P = (−0.956, 1.535, 0.71), where light L1 is hidden by the surface itself (acne) and light L2 is hidden by the surface itself (acne). The traced image (640 × 480, depth 2, no offset, so shadow acne shows) shows the whole scene.',
  },
};

describe('describe(): the picture in words', () => {
  it('has a default and a preset sentence for every demo of the registry', () => {
    expect(Object.keys(SENTENCES).sort()).toEqual(demos.map((d) => d.id).sort());
  });

  for (const [id, s] of Object.entries(SENTENCES)) {
    const demo = findDemo(id)!;
    it(`${id}: default`, () => expect(describeState(demo, defaults(demo))).toBe(s.default));
    it(`${id}: preset`, () => expect(describeState(demo, presetOf(demo))).toBe(s.preset));
  }
});
