/**
 * Bench section "accuracy": a unit sphere 1e7 away. The exact answer for the given doubles comes
 * from BigInt arithmetic (tests/core/intersections/support/exact.ts); we compare it with our
 * intersectRaySphere, three's Ray.intersectSphere and the textbook quadratic.
 */
import * as THREE from 'three';
import { intersectRaySphere, intersectRaysSphere, rayBatchOf, type Vec3 } from '../../src/core';
import { exactSphereT, exactSurfaceDistance } from '../core/intersections/support/exact';
import { printTable, rng, type BenchFigures, type BenchSection } from './harness';

/** The notes' formula verbatim in doubles: t = ((A • v) − sqrt((A • v)² − |v|² (|A|² − r²))) / |v|². */
export function naiveSphereT(o: Vec3, v: Vec3, c: Vec3, r: number): number | null {
  const a: Vec3 = [c[0] - o[0], c[1] - o[1], c[2] - o[2]];
  const qa = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const qb = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
  const qc = a[0] * a[0] + a[1] * a[1] + a[2] * a[2] - r * r;
  const disc = qb * qb - qa * qc;
  if (disc < 0) return null;
  const t0 = (qb - Math.sqrt(disc)) / qa;
  const t1 = (qb + Math.sqrt(disc)) / qa;
  return t0 >= 0 ? t0 : t1 >= 0 ? t1 : null;
}

interface Case { o: Vec3; d: Vec3; c: Vec3; r: number; exact: number }

function cases(qMin: number, qMax: number, seed: number, count: number): Case[] {
  const rand = rng(seed);
  const out: Case[] = [];
  while (out.length < count) {
    // A random unit direction d (as doubles), a unit sphere 1e7 along it, offset from the line by q < 0.9.
    const g: Vec3 = [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1];
    const lg = Math.hypot(...g);
    if (lg < 0.1 || lg > 1) continue;
    const d: Vec3 = [g[0] / lg, g[1] / lg, g[2] / lg];
    const w0: Vec3 = Math.abs(d[0]) < 0.9 ? [0, -d[2], d[1]] : [-d[2], 0, d[0]];
    const lw = Math.hypot(...w0);
    const q = qMin + rand() * (qMax - qMin);
    const c: Vec3 = [1e7 * d[0] + (q * w0[0]) / lw, 1e7 * d[1] + (q * w0[1]) / lw, 1e7 * d[2] + (q * w0[2]) / lw];
    const o: Vec3 = [0, 0, 0];
    const exact = exactSphereT(o, d, c, 1);
    if (exact === null) continue;
    out.push({ o, d, c, r: 1, exact });
  }
  return out;
}

function stats(xs: number[]): { median: number; max: number } {
  const s = [...xs].sort((a, b) => a - b);
  return { median: s[Math.floor(s.length / 2)], max: s[s.length - 1] };
}

const sci = (x: number) => (x === 0 ? '0' : x.toExponential(2));

function compare(title: string, list: Case[]): BenchFigures {
  const tErr = { ours: [] as number[], batch: [] as number[], three: [] as number[], naive: [] as number[] };
  // The batch kernel on the same rays (each against its own sphere: batches of one ray).
  const tBatch = new Float64Array(1);
  let batchSame = 0;
  const surf = { ours: [] as number[], three: [] as number[] };
  let threeMisses = 0, naiveMisses = 0;
  const ray = new THREE.Ray();
  const sphere = new THREE.Sphere();
  const target = new THREE.Vector3();
  for (const k of list) {
    const h = intersectRaySphere({ origin: k.o, direction: k.d }, { center: k.c, radius: k.r });
    if (h.kind !== 'hit') throw new Error('accuracy bench: our intersection missed a hit');
    tErr.ours.push(Math.abs(h.t - k.exact) / k.exact);
    surf.ours.push(Math.abs(exactSurfaceDistance(h.point, k.c, k.r)));
    intersectRaysSphere(rayBatchOf([{ origin: k.o, direction: k.d }]), { center: k.c, radius: k.r }, tBatch);
    tErr.batch.push(Math.abs(tBatch[0] - k.exact) / k.exact);
    if (Object.is(tBatch[0], h.t)) batchSame++;
    ray.origin.set(...k.o);
    ray.direction.set(...k.d);
    sphere.center.set(...k.c);
    sphere.radius = k.r;
    const p = ray.intersectSphere(sphere, target);
    if (p === null) threeMisses++;
    else {
      // three returns only the point; its t along the unit direction is (p − o) • d.
      const t3 = (p.x - k.o[0]) * k.d[0] + (p.y - k.o[1]) * k.d[1] + (p.z - k.o[2]) * k.d[2];
      tErr.three.push(Math.abs(t3 - k.exact) / k.exact);
      surf.three.push(Math.abs(exactSurfaceDistance([p.x, p.y, p.z], k.c, k.r)));
    }
    const tn = naiveSphereT(k.o, k.d, k.c, k.r);
    if (tn === null) naiveMisses++;
    else tErr.naive.push(Math.abs(tn - k.exact) / k.exact);
  }
  const row = (name: string, t: number[], sf: number[] | null, misses: number) => {
    const a = stats(t);
    const b = sf ? stats(sf) : null;
    return [name, sci(a.median), sci(a.max), b ? sci(b.median) : '', b ? sci(b.max) : '', `${misses} / ${list.length}`];
  };
  console.log(`\n${title}:`);
  printTable(
    ['method', 'rel. error of t (median)', '(max)', 'hit point off the surface (median)', '(max)', 'false misses'],
    [
      row('ours (intersectRaySphere)', tErr.ours, surf.ours, 0),
      row('ours, batch (intersectRaysSphere)', tErr.batch, null, tErr.batch.filter((e) => !(e < Infinity)).length),
      row('three.js (Ray.intersectSphere)', tErr.three, surf.three, threeMisses),
      row('textbook quadratic', tErr.naive, null, naiveMisses),
    ],
  );
  const ratio = stats(surf.three).median / stats(surf.ours).median;
  console.log(`ours: the hit point is ${ratio.toExponential(1)}× nearer the true surface than three's (medians).`);
  console.log(`batch: the same t as the per-call function (the same double) for ${batchSame} / ${list.length} rays.`);
  const fig = (t: number[]) => ({ medianRelError: stats(t).median, maxRelError: stats(t).max });
  return { ours: fig(tErr.ours), batch: { ...fig(tErr.batch), sameAsPerCall: batchSame, of: list.length }, three: { ...fig(tErr.three), falseMisses: threeMisses }, textbook: { ...fig(tErr.naive), falseMisses: naiveMisses } };
}

export const accuracySection: BenchSection = {
  name: 'accuracy',
  title: 'Accuracy: a unit sphere 1e7 away (exact answer by BigInt arithmetic)',
  run() {
    // 1. Axis-aligned: from the origin toward (1e7, 0, 0), radius 1: t = 1e7 − 1 exactly.
    const ours = intersectRaySphere({ origin: [0, 0, 0], direction: [1, 0, 0] }, { center: [1e7, 0, 0], radius: 1 });
    const three = new THREE.Ray(new THREE.Vector3(0, 0, 0), new THREE.Vector3(1, 0, 0)).intersectSphere(
      new THREE.Sphere(new THREE.Vector3(1e7, 0, 0), 1), new THREE.Vector3());
    console.log(`axis-aligned ray toward (1e7, 0, 0), r = 1: exact t = 1e7 − 1 = ${1e7 - 1}; ours ${ours.kind === 'hit' ? ours.t : ours.kind}; three ${three ? three.x : null}; naive ${naiveSphereT([0, 0, 0], [1, 0, 0], [1e7, 0, 0], 1)}`);
    console.log('(axis-aligned, every method is exact: the squares are exact integers. Oblique rays are where the forms differ.)');

    // 2. Oblique rays from the origin, unit directions, the unit sphere 1e7 away; the line passes
    //    the centre at q < 0.9 (ordinary) and at q in [0.9999, 0.99999] (grazing).
    const oblique = compare('1,000 oblique rays (unit directions), line at q < 0.9 from the centre', cases(0, 0.9, 7, 1000));
    const grazing = compare('1,000 grazing rays, q in [0.9999, 0.99999] (chord 0.009 … 0.03)', cases(0.9999, 0.99999, 8, 1000));
    console.log(`one ulp of 1e7 is ${sci(2 ** -29)}: no double point can be much nearer the surface than that.`);
    return { accuracy: { sphere1e7: { oblique, grazing } } };
  },
};
