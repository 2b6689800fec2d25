/**
 * Bench section "speed": ops/s of the core's hot functions next to three.js's equivalents, on
 * identical pre-generated random inputs (unit directions and normals, since three assumes them).
 * Ours returns fresh immutable results (that is the core's API); three writes into a target.
 */
import * as THREE from 'three';
import {
  cross, intersectRayPlane, intersectRayPolygon, intersectRaySphere, matMul,
  type Matrix, type Plane, type Ray, type Sphere, type Vec3,
} from '../../src/core';
import { formatOps, measurePair, pairFigures, printTable, rng, type BenchCase, type BenchFigures, type BenchSection } from './harness';

const N = 4096; // inputs per case (a power of two: the loops index with i & MASK)
const MASK = N - 1;

function unit(r: () => number): Vec3 {
  for (;;) {
    const v: Vec3 = [r() * 2 - 1, r() * 2 - 1, r() * 2 - 1];
    const l = Math.hypot(v[0], v[1], v[2]);
    if (l > 0.1 && l <= 1) return [v[0] / l, v[1] / l, v[2] / l];
  }
}
function point(r: () => number, s: number): Vec3 {
  return [(r() * 2 - 1) * s, (r() * 2 - 1) * s, (r() * 2 - 1) * s];
}
const v3 = (p: Vec3) => new THREE.Vector3(p[0], p[1], p[2]);

/** A pair of cases (ours, three's) for one operation. */
interface Pair {
  readonly label: string;
  /** Its name in the JSON figures (`perCall.<key>`). */
  readonly key: string;
  readonly ours: BenchCase;
  readonly three: BenchCase;
  /** Fraction of inputs that hit (for intersections), as a sanity check that both agree. */
  readonly hits?: [number, number];
}

function spherePair(): Pair {
  const r = rng(1);
  const rays: Ray[] = [], spheres: Sphere[] = [];
  const tRays: THREE.Ray[] = [], tSpheres: THREE.Sphere[] = [];
  for (let i = 0; i < N; i++) {
    const o = point(r, 10), c = point(r, 10);
    // Aim roughly at the sphere so that about half the rays hit.
    const aim = [c[0] - o[0] + (r() - 0.5) * 6, c[1] - o[1] + (r() - 0.5) * 6, c[2] - o[2] + (r() - 0.5) * 6];
    const l = Math.hypot(aim[0], aim[1], aim[2]);
    const d: Vec3 = [aim[0] / l, aim[1] / l, aim[2] / l];
    const rad = 0.5 + r() * 2;
    rays.push({ origin: o, direction: d });
    spheres.push({ center: c, radius: rad });
    tRays.push(new THREE.Ray(v3(o), v3(d)));
    tSpheres.push(new THREE.Sphere(v3(c), rad));
  }
  const target = new THREE.Vector3();
  return {
    label: 'ray–sphere',
    key: 'sphere',
    ours: {
      name: 'intersectRaySphere',
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) {
          const h = intersectRaySphere(rays[i & MASK], spheres[i & MASK]);
          if (h.kind === 'hit') s += h.t;
        }
        return s;
      },
    },
    three: {
      name: 'Ray.intersectSphere',
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) {
          const p = tRays[i & MASK].intersectSphere(tSpheres[i & MASK], target);
          if (p !== null) s += p.x;
        }
        return s;
      },
    },
    hits: [
      rays.filter((ray, i) => intersectRaySphere(ray, spheres[i]).kind === 'hit').length / N,
      tRays.filter((ray, i) => ray.intersectSphere(tSpheres[i], target) !== null).length / N,
    ],
  };
}

function planePair(): Pair {
  const r = rng(2);
  const rays: Ray[] = [], planes: Plane[] = [];
  const tRays: THREE.Ray[] = [], tPlanes: THREE.Plane[] = [];
  for (let i = 0; i < N; i++) {
    const o = point(r, 10), d = unit(r), nrm = unit(r);
    const dist = (r() * 2 - 1) * 10;
    rays.push({ origin: o, direction: d });
    planes.push({ normal: nrm, d: dist });
    tRays.push(new THREE.Ray(v3(o), v3(d)));
    tPlanes.push(new THREE.Plane(v3(nrm), -dist)); // three: N • P + constant = 0
  }
  const target = new THREE.Vector3();
  return {
    label: 'ray–plane',
    key: 'plane',
    ours: {
      name: 'intersectRayPlane',
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) {
          const h = intersectRayPlane(rays[i & MASK], planes[i & MASK]);
          if (h.kind === 'hit') s += h.t;
        }
        return s;
      },
    },
    three: {
      name: 'Ray.intersectPlane',
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) {
          const p = tRays[i & MASK].intersectPlane(tPlanes[i & MASK], target);
          if (p !== null) s += p.x;
        }
        return s;
      },
    },
    hits: [
      rays.filter((ray, i) => intersectRayPlane(ray, planes[i]).kind === 'hit').length / N,
      tRays.filter((ray, i) => ray.intersectPlane(tPlanes[i], target) !== null).length / N,
    ],
  };
}

function trianglePair(): Pair {
  const r = rng(3);
  const rays: Ray[] = [], tris: (readonly Vec3[])[] = [];
  const tRays: THREE.Ray[] = [], tTris: [THREE.Vector3, THREE.Vector3, THREE.Vector3][] = [];
  for (let i = 0; i < N; i++) {
    const c = point(r, 5);
    const tri: Vec3[] = [0, 1, 2].map(() => {
      const p = point(r, 2);
      return [c[0] + p[0], c[1] + p[1], c[2] + p[2]] as Vec3;
    });
    const o = point(r, 10);
    const aim = [c[0] - o[0] + (r() - 0.5) * 3, c[1] - o[1] + (r() - 0.5) * 3, c[2] - o[2] + (r() - 0.5) * 3];
    const l = Math.hypot(aim[0], aim[1], aim[2]);
    const d: Vec3 = [aim[0] / l, aim[1] / l, aim[2] / l];
    rays.push({ origin: o, direction: d });
    tris.push(tri);
    tRays.push(new THREE.Ray(v3(o), v3(d)));
    tTris.push([v3(tri[0]), v3(tri[1]), v3(tri[2])]);
  }
  const target = new THREE.Vector3();
  return {
    label: 'ray–triangle',
    key: 'triangle',
    ours: {
      name: 'intersectRayPolygon (triangle)',
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) {
          const h = intersectRayPolygon(rays[i & MASK], tris[i & MASK]);
          if (h.kind === 'hit') s += h.t;
        }
        return s;
      },
    },
    three: {
      name: 'Ray.intersectTriangle',
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) {
          const t = tTris[i & MASK];
          const p = tRays[i & MASK].intersectTriangle(t[0], t[1], t[2], false, target);
          if (p !== null) s += p.x;
        }
        return s;
      },
    },
    hits: [
      rays.filter((ray, i) => intersectRayPolygon(ray, tris[i]).kind === 'hit').length / N,
      tRays.filter((ray, i) => ray.intersectTriangle(tTris[i][0], tTris[i][1], tTris[i][2], false, target) !== null).length / N,
    ],
  };
}

function matMulPair(): Pair {
  const r = rng(4);
  const as: Matrix[] = [], bs: Matrix[] = [];
  const tAs: THREE.Matrix4[] = [], tBs: THREE.Matrix4[] = [];
  const m4 = () => [0, 1, 2, 3].map(() => [0, 1, 2, 3].map(() => r() * 2 - 1));
  for (let i = 0; i < N; i++) {
    const a = m4(), b = m4();
    as.push(a);
    bs.push(b);
    // three's set() takes row-major arguments; the product of the same matrices either way.
    tAs.push(new THREE.Matrix4().set(...(a.flat() as [number, number, number, number, number, number, number, number, number, number, number, number, number, number, number, number])));
    tBs.push(new THREE.Matrix4().set(...(b.flat() as [number, number, number, number, number, number, number, number, number, number, number, number, number, number, number, number])));
  }
  const target = new THREE.Matrix4();
  return {
    label: 'matMul 4×4',
    key: 'matMul',
    ours: {
      name: 'matMul',
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) s += matMul(as[i & MASK], bs[i & MASK])[3][3];
        return s;
      },
    },
    three: {
      name: 'Matrix4.multiplyMatrices',
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) s += target.multiplyMatrices(tAs[i & MASK], tBs[i & MASK]).elements[15];
        return s;
      },
    },
  };
}

function crossPair(): Pair {
  const r = rng(5);
  const as: Vec3[] = [], bs: Vec3[] = [];
  const tAs: THREE.Vector3[] = [], tBs: THREE.Vector3[] = [];
  for (let i = 0; i < N; i++) {
    const a = point(r, 10), b = point(r, 10);
    as.push(a);
    bs.push(b);
    tAs.push(v3(a));
    tBs.push(v3(b));
  }
  const target = new THREE.Vector3();
  return {
    label: 'cross',
    key: 'cross',
    ours: {
      name: 'cross',
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) s += cross(as[i & MASK], bs[i & MASK])[0];
        return s;
      },
    },
    three: {
      name: 'Vector3.crossVectors',
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) s += target.crossVectors(tAs[i & MASK], tBs[i & MASK]).x;
        return s;
      },
    },
  };
}

export const speedSection: BenchSection = {
  name: 'speed',
  title: 'Speed, per call: the core vs three.js (ops/s, median of 7 interleaved rounds; ratio = ours / three)',
  run() {
    const pairs = [spherePair(), planePair(), trianglePair(), matMulPair(), crossPair()];
    const rows: string[][] = [];
    const perCall: Record<string, BenchFigures> = {};
    for (const p of pairs) {
      const [ours, three] = measurePair(p.ours, p.three);
      const ratio = ours.opsPerSec / three.opsPerSec;
      perCall[p.key] = pairFigures(ours, three);
      rows.push([
        p.label,
        `${p.ours.name}`,
        formatOps(ours.opsPerSec),
        `${p.three.name}`,
        formatOps(three.opsPerSec),
        `${ratio.toFixed(2)}×${ratio < 0.5 ? '  (< 0.5)' : ''}`,
        p.hits ? `${(p.hits[0] * 100).toFixed(1)}% / ${(p.hits[1] * 100).toFixed(1)}%` : '',
      ]);
    }
    printTable(['operation', 'ours', 'ops/s', 'three.js', 'ops/s', 'ours/three', 'hits ours/three'], rows);
    console.log(
      '\nNot like for like: every call of ours checks its inputs (misuse throws, naming the argument) and\n' +
        'returns a fresh immutable result (an object and a point tuple); three checks nothing and writes\n' +
        'into a target the caller owns. Ours also takes any |v| and uses the stable (more costly) forms.',
    );
    return { perCall };
  },
};
