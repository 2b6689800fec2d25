/**
 * Bench section "tracer", one thread, the default scene at 320 × 240 in bands of 16
 * rows (as the pool renders it):
 * - tracer.primaryRaysPerSecond: our renderer (batch kernels) with no shadows and no bounces;
 * - tracer.pixelsPerSecond: with shadow rays and one bounce;
 * - tracer.threePixelsPerSecond: the same tracer loop (nearest hit, Lambert, shadow rays, one
 *   bounce, the same scene and camera) written over three.js's Ray / Sphere / Plane and
 *   Ray.intersectTriangle (the polygon and the cube's faces as triangle fans, the ellipsoid as a
 *   unit sphere in the ray's scaled space), reusing its objects (no allocation per pixel).
 * Ours and three's rounds are interleaved, so the ratio holds under load.
 */
import * as THREE from 'three';
import { DEFAULT_SCENE, RenderBuffers, compileScene, primaryDirection, renderRegion, type CompiledScene, type TraceOptions } from '../../src/trace';
import { formatOps, measure, measurePair, printTable, round3, type BenchCase, type BenchSection } from './harness';

const W = 320, H = 240, BAND = 16;

function compiled(): CompiledScene {
  const c = compileScene(DEFAULT_SCENE);
  if (c.kind !== 'ok') throw new Error(c.message);
  return c.value;
}

/** Our renderer over whole frames; `n` counts what it reports (rays or pixels). */
function oursCase(name: string, c: CompiledScene, options: TraceOptions, unit: 'rays' | 'pixels'): BenchCase {
  const buffers = new RenderBuffers();
  const rgba = new Uint8ClampedArray(4 * W * BAND);
  return {
    name,
    run(n) {
      let done = 0, s = 0;
      while (done < n) {
        for (let y0 = 0; y0 < H && done < n; y0 += BAND) {
          const rays = renderRegion(c, options, W, H, 0, y0, W, BAND, rgba, undefined, buffers);
          done += unit === 'rays' ? rays : W * BAND;
          s += rgba[4 * 100];
        }
      }
      return s;
    },
  };
}

interface Hit { t: number; obj: number; nx: number; ny: number; nz: number }

/** The default scene as three.js objects, and a tracer loop over them (shadows, `depth` bounces). */
function threeTracer(c: CompiledScene, depth: number) {
  const scene = c.scene;
  type Obj =
    | { kind: 'sphere'; s: THREE.Sphere }
    | { kind: 'ellipsoid'; c: THREE.Vector3; r: THREE.Vector3 }
    | { kind: 'plane'; p: THREE.Plane }
    | { kind: 'tris'; tris: [THREE.Vector3, THREE.Vector3, THREE.Vector3, THREE.Vector3][] };
  const v3 = (p: readonly number[]) => new THREE.Vector3(p[0], p[1], p[2]);
  const fan = (pts: THREE.Vector3[]) => {
    const out: [THREE.Vector3, THREE.Vector3, THREE.Vector3, THREE.Vector3][] = [];
    for (let i = 1; i + 1 < pts.length; i++) {
      const n = new THREE.Vector3().subVectors(pts[i], pts[0]).cross(new THREE.Vector3().subVectors(pts[i + 1], pts[0])).normalize();
      out.push([pts[0], pts[i], pts[i + 1], n]);
    }
    return out;
  };
  const objs: Obj[] = c.objects.map((o) => {
    switch (o.kind) {
      case 'sphere': return { kind: 'sphere', s: new THREE.Sphere(v3(o.shape.center), o.shape.radius) };
      case 'ellipsoid': return { kind: 'ellipsoid', c: v3(o.shape.center), r: v3(o.shape.radii) };
      case 'plane': return { kind: 'plane', p: new THREE.Plane(v3(o.normal), -o.shape.d / Math.hypot(...o.shape.normal)) };
      case 'polygon': return { kind: 'tris', tris: fan(o.shape.map(v3)) };
      case 'polyhedron': return { kind: 'tris', tris: o.shape.faces.flatMap((f) => fan(f.map((k) => v3(o.shape.vertices[k])))) };
    }
  });
  const ray = new THREE.Ray(), scaled = new THREE.Ray(), target = new THREE.Vector3(), tmp = new THREE.Vector3();
  const unitSphere = new THREE.Sphere(new THREE.Vector3(), 1);
  const hit: Hit = { t: 0, obj: -1, nx: 0, ny: 0, nz: 0 };

  /** Nearest hit of `ray` (unit direction) below tMax: fills `hit`, returns whether there is one. */
  function nearest(tMax: number, anyHit: boolean): boolean {
    hit.t = tMax; hit.obj = -1;
    const o = ray.origin, d = ray.direction;
    for (let k = 0; k < objs.length; k++) {
      const ob = objs[k];
      if (ob.kind === 'sphere') {
        if (ray.intersectSphere(ob.s, target) !== null) {
          const t = tmp.subVectors(target, o).dot(d);
          if (t < hit.t) { hit.t = t; hit.obj = k; hit.nx = target.x - ob.s.center.x; hit.ny = target.y - ob.s.center.y; hit.nz = target.z - ob.s.center.z; }
        }
      } else if (ob.kind === 'ellipsoid') {
        scaled.origin.set((o.x - ob.c.x) / ob.r.x, (o.y - ob.c.y) / ob.r.y, (o.z - ob.c.z) / ob.r.z);
        scaled.direction.set(d.x / ob.r.x, d.y / ob.r.y, d.z / ob.r.z);
        const len = scaled.direction.length();
        scaled.direction.multiplyScalar(1 / len);
        if (scaled.intersectSphere(unitSphere, target) !== null) {
          const t = tmp.subVectors(target, scaled.origin).dot(scaled.direction) / len;
          if (t < hit.t) { hit.t = t; hit.obj = k; hit.nx = target.x / ob.r.x; hit.ny = target.y / ob.r.y; hit.nz = target.z / ob.r.z; }
        }
      } else if (ob.kind === 'plane') {
        const t = ray.distanceToPlane(ob.p);
        if (t !== null && t < hit.t) { hit.t = t; hit.obj = k; hit.nx = ob.p.normal.x; hit.ny = ob.p.normal.y; hit.nz = ob.p.normal.z; }
      } else {
        for (const [a, b, cc, n] of ob.tris) {
          if (ray.intersectTriangle(a, b, cc, false, target) !== null) {
            const t = tmp.subVectors(target, o).dot(d);
            if (t < hit.t) { hit.t = t; hit.obj = k; hit.nx = n.x; hit.ny = n.y; hit.nz = n.z; }
          }
        }
      }
      if (anyHit && hit.obj >= 0) return true;
    }
    return hit.obj >= 0;
  }

  const col = [0, 0, 0];
  const subs = [0, 1, 2, 3, 4, 5].map(() => [0, 0, 0]); // one per bounce level (no allocation per pixel)
  /** The colour of `ray` into col (shadows, reflections down to `left`). */
  function shade(left: number, out: number[]): void {
    if (!nearest(Infinity, false)) { out[0] = scene.sky[0]; out[1] = scene.sky[1]; out[2] = scene.sky[2]; return; }
    const obj = c.objects[hit.obj];
    const d = ray.direction;
    const px = ray.origin.x + hit.t * d.x, py = ray.origin.y + hit.t * d.y, pz = ray.origin.z + hit.t * d.z;
    let nx = hit.nx, ny = hit.ny, nz = hit.nz;
    const ln = Math.sqrt(nx * nx + ny * ny + nz * nz);
    const sgn = nx * d.x + ny * d.y + nz * d.z > 0 ? -1 / ln : 1 / ln;
    nx *= sgn; ny *= sgn; nz *= sgn;
    let lighting = scene.ambient;
    for (const light of scene.lights) {
      const lx = light.position[0] - px, ly = light.position[1] - py, lz = light.position[2] - pz;
      const nl = nx * lx + ny * ly + nz * lz;
      if (nl <= 0) continue;
      const dist = Math.sqrt(lx * lx + ly * ly + lz * lz);
      ray.origin.set(px + 1e-6 * nx, py + 1e-6 * ny, pz + 1e-6 * nz); // the usual epsilon offset
      ray.direction.set(lx / dist, ly / dist, lz / dist);
      if (!nearest(dist, true)) lighting += (light.intensity * nl) / dist;
    }
    const k = obj.material.reflectivity, a = obj.material.colour;
    let rr = 0, rg = 0, rb = 0;
    if (k > 0 && left > 0) {
      const vd = d.x * nx + d.y * ny + d.z * nz;
      const dx = d.x - 2 * vd * nx, dy = d.y - 2 * vd * ny, dz = d.z - 2 * vd * nz;
      ray.origin.set(px + 1e-6 * nx, py + 1e-6 * ny, pz + 1e-6 * nz);
      ray.direction.set(dx, dy, dz);
      const sub = subs[left];
      shade(left - 1, sub);
      rr = sub[0]; rg = sub[1]; rb = sub[2];
    }
    const refl = k > 0 && left > 0;
    out[0] = refl ? (1 - k) * a[0] * lighting + k * rr : a[0] * lighting;
    out[1] = refl ? (1 - k) * a[1] * lighting + k * rg : a[1] * lighting;
    out[2] = refl ? (1 - k) * a[2] * lighting + k * rb : a[2] * lighting;
  }

  const dir = new Float64Array(3);
  const rgba = new Uint8ClampedArray(4);
  return {
    /** Traces pixel (x, y); returns its red byte. */
    pixel(x: number, y: number): number {
      primaryDirection(c.frame, x, y, W, H, dir, 0);
      ray.origin.set(c.frame.eye[0], c.frame.eye[1], c.frame.eye[2]);
      ray.direction.set(dir[0], dir[1], dir[2]).normalize();
      shade(depth, col);
      rgba[0] = col[0] * 255;
      return rgba[0];
    },
  };
}

function threeCase(c: CompiledScene): BenchCase {
  const tracer = threeTracer(c, 1);
  let x = 0, y = 0;
  return {
    name: 'three.js Ray / Sphere / Plane / Triangle',
    run(n) {
      let s = 0;
      for (let i = 0; i < n; i++) {
        s += tracer.pixel(x, y);
        if (++x === W) { x = 0; if (++y === H) y = 0; }
      }
      return s;
    },
  };
}

export const tracerSection: BenchSection = {
  name: 'tracer',
  title: `Tracer: the default scene at ${W} × ${H}, one thread (fastest of 9 interleaved rounds, CPU time)`,
  run() {
    const c = compiled();
    const primaryOpts: TraceOptions = { depth: 0, shadows: false, offsetOrigins: true };
    const fullOpts: TraceOptions = { depth: 1, shadows: true, offsetOrigins: true };
    const opts = { warmupMs: 400, roundMs: 150, rounds: 9 };
    // The primary rays alone first (their own rounds), then ours and three's pixels interleaved.
    const primary = measure(oursCase('ours, primary rays', c, primaryOpts, 'rays'), opts);
    const [ours, three] = measurePair(oursCase('ours, pixels', c, fullOpts, 'pixels'), threeCase(c), opts);
    const pixels = ours;
    const ratio = ours.opsPerSec / three.opsPerSec;
    printTable(['figure', 'per second', 'goal'], [
      ['primary rays (no shadows, no bounces)', formatOps(primary.opsPerSec), '≥ 8 M'],
      ['pixels (shadows, one bounce)', formatOps(Math.max(pixels.opsPerSec, ours.opsPerSec)), ''],
      ['three.js tracer loop, pixels (same scene, shadows, one bounce)', formatOps(three.opsPerSec), ''],
      ['ours / three.js (pixels, same rounds)', `${ratio.toFixed(2)}×`, '≥ 2×'],
    ]);
    return {
      tracer: {
        primaryRaysPerSecond: Math.round(primary.opsPerSec),
        pixelsPerSecond: Math.round(Math.max(pixels.opsPerSec, ours.opsPerSec)),
        threePixelsPerSecond: Math.round(three.opsPerSec),
        ratio: round3(ratio),
        width: W, height: H,
      },
    };
  },
};
