/**
 * The loops of the ray–sphere and ray–ellipsoid kernels (SPEC topics 18, 20) over a batch of
 * rays, shared by intersectRaySphere / intersectRayEllipsoid (one ray) and intersectRaysSphere /
 * intersectRaysEllipsoid; the arithmetic is sphere.ts's.
 * @internal
 */
// (isClearMiss, isOrdinary and sphereHit: named in the docs; the sphere loop writes them out.)
import { CHECK_ROOTS, ELLIPSOID, quadricCold, sphereRoots, type isClearMiss, type isOrdinary, type sphereHit } from './sphere';
import { HIT, MISS_TOO_FLAT, MISS_ZERO_DIRECTION } from './scalar';

/**
 * Rays `first … first + count − 1` (origins in `o`, directions in `d`, 3 numbers a ray) against
 * a prepared sphere or ellipsoid `q`: the smallest root t ≥ 0 of
 * `|w|² t² − 2 (A • w) t + (|A|² − r²) = 0` (the far one when P0 is inside), with A = C − P0 and
 * w = v for the sphere, `A = (C − P0) M`, `w = v M`, r = 1 for the ellipsoid (topic 20), into
 * `tOut[i]` (Infinity for a miss). Returns the number of hits; `out` holds the last ray's
 * `[t, other root, inside, HIT or miss code]` (the per-call functions pass one ray; t, other
 * and inside only when it hit).
 *
 * The loops are inside the kernel (performance): the tracer calls it once per object and wave,
 * so nothing depends on V8 inlining a kernel into the tracer's loops (a kernel it does not
 * inline gets its doubles boxed, one allocation each). Extremes go to cold functions.
 */
export function quadricRays(
  q: Float64Array, o: Float64Array, d: Float64Array, first: number, count: number, tOut: Float64Array, out: Float64Array,
): number {
  if (q[7] !== ELLIPSOID) {
    // (Rays from index 0: V8 compiles the sphere loop some 5 % faster with its start a constant.)
    return first === 0 ? sphereRays(q, o, d, count, tOut, out) : sphereRays(q, o.subarray(3 * first), d.subarray(3 * first), count, tOut.subarray(first), out);
  }
  const cx = q[0], cy = q[1], cz = q[2], r = q[3], ea = q[4], eb = q[5], ec = q[6];
  const rr = r * r;
  let hits = 0;
  let last = HIT;
  for (let i = first, j = 3 * first, end = first + count; i < end; i++, j += 3) {
    const ox = o[j], oy = o[j + 1], oz = o[j + 2], vx = d[j], vy = d[j + 1], vz = d[j + 2];
    let code = HIT;
    ray: {
      // The ellipsoid: the unit sphere in the space scaled by M = diag(1/a, 1/b, 1/c).
      if (vx === 0 && vy === 0 && vz === 0) { code = MISS_ZERO_DIRECTION; break ray; }
      const ax = (cx - ox) / ea, ay = (cy - oy) / eb, az = (cz - oz) / ec, wx = vx / ea, wy = vy / eb, wz = vz / ec;
      if (!(wx - wx + (wy - wy) + (wz - wz) + (ax - ax) + (ay - ay) + (az - az) === 0) || (wx === 0 && wy === 0 && wz === 0)) { code = MISS_TOO_FLAT; break ray; }
      code = sphereRoots(ax, ay, az, wx, wy, wz, r, rr, out);
      // (|A| bounds |C − P0| only in units of the half-axes: |P0| is checked here.)
      if (code === HIT && !(Math.abs(ox) + Math.abs(oy) + Math.abs(oz) < 1e300)) code = CHECK_ROOTS;
      if (code <= CHECK_ROOTS) code = quadricCold(code, ax, ay, az, wx, wy, wz, r, ox, oy, oz, vx, vy, vz, out);
    }
    last = code;
    if (code === HIT) { tOut[i] = out[0]; hits++; } else tOut[i] = Infinity;
  }
  out[3] = last;
  return hits;
}

/** The rays that may hit the sphere (their indices), listed by {@link sphereRays}' first pass; grown on demand. */
let candidates = new Int32Array(1024);

/**
 * {@link quadricRays} for a sphere (A = C − P0, w = v), rays 0 … count − 1, in two passes. Most rays of a scene
 * miss a given sphere, and which ones is as good as random to the processor: one loop deciding
 * hit or miss ray by ray spends more time on mispredicted branches than on arithmetic. So the
 * first pass decides every clear miss ({@link isClearMiss}: final, tOut stays Infinity) with no
 * branch on the answer, and lists the other rays; the second computes their roots, nearly all
 * hits. Each ray gets exactly the doubles, and the code, that {@link sphereRoots} gives it
 * alone: the second pass makes {@link sphereHit}'s operations in its order, and leaves to
 * {@link sphereRay} the rare rays sphereHit would not report as an ordinary hit, and those
 * outside the ordinary range ({@link isOrdinary}); a batch whose rays sum qa + m to 2e100 or
 * more (one ray beyond it, or very many near it), or a sphere centre beyond 1e299, is done ray
 * by ray by sphereRay.
 */
function sphereRays(q: Float64Array, o: Float64Array, d: Float64Array, count: number, tOut: Float64Array, out: Float64Array): number {
  const cx = q[0], cy = q[1], cz = q[2], r = q[3];
  const rr = r * r;
  if (candidates.length < count) candidates = new Int32Array(count);
  const list = candidates;
  tOut.fill(Infinity, 0, count);
  // `scale` sums isOrdinary's qa + m over the batch: below 2e100 it bounds each ray's (the terms
  // are positive; NaN and ±Infinity stay), at one addition a ray instead of two comparisons.
  let listed = 0, scale = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) {
    const vx = d[j], vy = d[j + 1], vz = d[j + 2];
    const ax = cx - o[j], ay = cy - o[j + 1], az = cz - o[j + 2];
    const qa = vx * vx + vy * vy + vz * vz, aa = ax * ax + ay * ay + az * az, qb = ax * vx + ay * vy + az * vz;
    scale += qa + (aa + rr);
    list[listed] = i;
    // isClearMiss, written so that V8 compiles no branch on it: `+!(…)` (an `if`, a
    // `cond ? 0 : 1` or an `&&` becomes a branch, mispredicted for one ray in four in a scene).
    // `+ 1e-200` also keeps isOrdinary's other half for these claims: a claimed miss has
    // |A|² |v|², hence qa · m, above 1e-200. (1 − 32 ε is CLEAR_MISS: a constant of another
    // module would be loaded and checked at every ray.)
    listed += +!((aa * (1 - 32 * Number.EPSILON) - rr) * qa > qb * qb + 1e-200);
  }
  // In the ordinary range |A| < 1.5e50: a centre below 1e299 bounds |P0| below 1e300, as
  // sphereRoots' hits require, with no check per ray.
  let hits = 0;
  if (!(scale < 2e100) || !(Math.abs(cx) + Math.abs(cy) + Math.abs(cz) < 1e299)) {
    for (let i = 0; i < count; i++) hits += sphereRay(q, o, d, i, tOut, out);
    return hits;
  }
  // The rays left to sphereRay (outside the ordinary range, a tangent at the origin, roots to
  // check) are listed again at the front (entries already read), and done after the loop: no
  // call in it.
  let rest = 0;
  for (let c = 0; c < listed; c++) {
    const i = list[c], j = 3 * i;
    const vx = d[j], vy = d[j + 1], vz = d[j + 2];
    const ax = cx - o[j], ay = cy - o[j + 1], az = cz - o[j + 2];
    const qa = vx * vx + vy * vy + vz * vz, aa = ax * ax + ay * ay + az * az, qb = ax * vx + ay * vy + az * vz;
    if (!(qa * (aa + rr) > 1e-200)) {
      // isOrdinary's other half (the first is the batch's scale): else sphereRay's.
      list[rest++] = i;
      continue;
    }
    // sphereHit's operations in its order (the same doubles: tests/core/kernels/sphere.test.ts),
    // written out: V8 compiles this loop some 6 % faster than with sphereHit inlined.
    const px = ay * vz - az * vy, py = az * vx - ax * vz, pz = ax * vy - ay * vx;
    const disc = qa * rr - (px * px + py * py + pz * pz);
    if (!(disc >= 0)) continue;
    const qc = aa - rr;
    const big = qb >= 0 ? qb + Math.sqrt(disc) : qb - Math.sqrt(disc);
    if (big < 0 && qc > 0) continue;
    const near = qc / big; // (big = 0 gives ±Infinity or NaN: left to sphereRay)
    if (!(Math.abs(near) < 1e250)) {
      list[rest++] = i;
      continue;
    }
    tOut[i] = (big > 0 && qc < 0 ? big / qa : near) + 0;
    hits++;
  }
  for (let c = 0; c < rest; c++) hits += sphereRay(q, o, d, list[c], tOut, out);
  // The last ray's numbers and code in out, as a batch of one gives them.
  if (count > 0) sphereRay(q, o, d, count - 1, tOut, out);
  else out[3] = HIT;
  return hits;
}

/**
 * Ray i against the sphere alone, as {@link sphereRoots} and the cold paths decide it: its t
 * into `tOut[i]` (Infinity for a miss), `out = [t, other root, inside, code]`; 1 for a hit.
 */
function sphereRay(q: Float64Array, o: Float64Array, d: Float64Array, i: number, tOut: Float64Array, out: Float64Array): number {
  const j = 3 * i, r = q[3];
  const ox = o[j], oy = o[j + 1], oz = o[j + 2], vx = d[j], vy = d[j + 1], vz = d[j + 2];
  const ax = q[0] - ox, ay = q[1] - oy, az = q[2] - oz;
  let code = sphereRoots(ax, ay, az, vx, vy, vz, r, r * r, out);
  if (code === HIT && !(Math.abs(ox) + Math.abs(oy) + Math.abs(oz) < 1e300)) code = CHECK_ROOTS;
  if (code <= CHECK_ROOTS) code = quadricCold(code, ax, ay, az, vx, vy, vz, r, ox, oy, oz, vx, vy, vz, out);
  out[3] = code;
  tOut[i] = code === HIT ? out[0] : Infinity;
  return code === HIT ? 1 : 0;
}
