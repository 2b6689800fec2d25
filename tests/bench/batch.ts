/**
 * Bench section "batch": the batch kernels (intersectRaysSphere / Plane / Polygon) over
 * 4096 rays against one shape, next to three.js's per-ray methods (Ray.intersectSphere,
 * intersectPlane, intersectTriangle) over the same rays (unit directions, since three assumes
 * them). Ours writes each ray's t into a Float64Array, with the stable formulas; three writes
 * the point into a target. Rays/s, fastest of 9 interleaved rounds, CPU time.
 */
import * as THREE from 'three';
import {
  intersectRaysPlane, intersectRaysPolygon, intersectRaysSphere, rayBatchOf,
  type Plane, type Ray, type RayBatch, type Sphere, type Vec3,
} from '../../src/core';
import { formatOps, measurePair, pairFigures, printTable, rng, type BenchCase, type BenchFigures, type BenchSection } from './harness';

const N = 4096;
const MASK = N - 1;

/** N rays from random origins in [−10, 10]³ with unit directions aimed near `target` (spread ±s). */
function raysToward(seed: number, target: Vec3, s: number): Ray[] {
  const r = rng(seed);
  const rays: Ray[] = [];
  for (let i = 0; i < N; i++) {
    const o: Vec3 = [(r() * 2 - 1) * 10, (r() * 2 - 1) * 10, (r() * 2 - 1) * 10];
    const aim = [target[0] - o[0] + (r() - 0.5) * s, target[1] - o[1] + (r() - 0.5) * s, target[2] - o[2] + (r() - 0.5) * s];
    const l = Math.hypot(aim[0], aim[1], aim[2]);
    rays.push({ origin: o, direction: [aim[0] / l, aim[1] / l, aim[2] / l] });
  }
  return rays;
}

const v3 = (p: Vec3) => new THREE.Vector3(p[0], p[1], p[2]);

/** Our case: n rays as ⌊n / N⌋ whole batches and one partial batch (a view of the first rays). */
function batchCase(name: string, batch: RayBatch, kernel: (b: RayBatch, t: Float64Array) => number): BenchCase {
  const tOut = new Float64Array(N);
  return {
    name,
    run(n) {
      let s = 0;
      for (let done = 0; done < n; done += N) {
        const count = Math.min(N, n - done);
        kernel(count === N ? batch : { count, origins: batch.origins, directions: batch.directions }, tOut);
        s += tOut[count - 1] === Infinity ? 0 : tOut[count - 1];
      }
      return s;
    },
  };
}

interface BatchPair {
  readonly label: string;
  readonly key: string;
  readonly ours: BenchCase;
  readonly three: BenchCase;
  readonly hits: [number, number];
}

/**
 * One operation: our batch function over the rays, and three's per-ray method (`hit(ray, target)`,
 * the point or null) over the same rays as THREE.Ray objects.
 */
function pairOf(
  label: string, key: string, name: string, threeName: string, rays: Ray[],
  ours: (b: RayBatch, t: Float64Array) => number, hit: (ray: THREE.Ray, target: THREE.Vector3) => THREE.Vector3 | null,
): BatchPair {
  const batch = rayBatchOf(rays);
  const tRays = rays.map((r) => new THREE.Ray(v3(r.origin), v3(r.direction)));
  const target = new THREE.Vector3();
  return {
    label, key,
    ours: batchCase(name, batch, ours),
    three: {
      name: threeName,
      run(n) {
        let s = 0;
        for (let i = 0; i < n; i++) {
          const p = hit(tRays[i & MASK], target);
          if (p !== null) s += p.x;
        }
        return s;
      },
    },
    hits: [ours(batch, new Float64Array(N)) / N, tRays.filter((r) => hit(r, target) !== null).length / N],
  };
}

function pairs(): BatchPair[] {
  const sphere: Sphere = { center: [1, 2, 3], radius: 2 };
  const tSphere = new THREE.Sphere(v3(sphere.center), sphere.radius);
  const plane: Plane = { normal: [0.48, 0.6, 0.64], d: 1.5 };
  const tPlane = new THREE.Plane(v3(plane.normal), -plane.d); // three: N • P + constant = 0
  const tri: Vec3[] = [[-1, -1, 0.5], [2.5, -0.5, 1], [0, 2, -0.5]];
  const [a, b, c] = tri.map(v3);
  return [
    pairOf('ray–sphere', 'sphere', 'intersectRaysSphere', 'Ray.intersectSphere', raysToward(11, sphere.center, 8),
      (bt, t) => intersectRaysSphere(bt, sphere, t), (r, tg) => r.intersectSphere(tSphere, tg)),
    pairOf('ray–plane', 'plane', 'intersectRaysPlane', 'Ray.intersectPlane', raysToward(12, [1, 1, 1], 30),
      (bt, t) => intersectRaysPlane(bt, plane, t), (r, tg) => r.intersectPlane(tPlane, tg)),
    pairOf('ray–triangle', 'triangle', 'intersectRaysPolygon (triangle)', 'Ray.intersectTriangle', raysToward(13, [0.5, 0.2, 0.3], 5),
      (bt, t) => intersectRaysPolygon(bt, tri, t), (r, tg) => r.intersectTriangle(a, b, c, false, tg)),
  ];
}

export const batchSection: BenchSection = {
  name: 'batch',
  title: 'Speed, batch: our batch kernels (4096 rays a call, one shape) vs three.js per ray (rays/s, fastest of 9 interleaved rounds, CPU time)',
  run() {
    const batch: Record<string, BenchFigures> = {};
    const rows: string[][] = [];
    for (const p of pairs()) {
      const [ours, three] = measurePair(p.ours, p.three);
      batch[p.key] = { ...pairFigures(ours, three), hitRate: p.hits[0] };
      const ratio = ours.opsPerSec / three.opsPerSec;
      rows.push([p.label, p.ours.name, formatOps(ours.opsPerSec), p.three.name, formatOps(three.opsPerSec),
        `${ratio.toFixed(2)}×${ratio < 1 ? '  (< 1)' : ''}`, `${(p.hits[0] * 100).toFixed(1)}% / ${(p.hits[1] * 100).toFixed(1)}%`]);
    }
    printTable(['operation', 'ours (batch)', 'rays/s', 'three.js (per ray)', 'rays/s', 'ours/three', 'hits ours/three'], rows);
    console.log('\nGoal: ≥ 1.0× each. Ours: the stable formulas (any |v|), t of every ray, the same doubles as the per-call functions.');
    return { batch };
  },
};
