/**
 * Misuse checks. The core throws (rather than returning a failure value) only for misuse:
 * a tuple of the wrong length, NaN or ±Infinity in an input, a negative radius. Every message
 * names the function and the argument, so a course author sees at once what was wrong.
 */
import type { Vec, Vec3, Matrix } from './types';

function describe(value: unknown): string {
  if (Array.isArray(value)) return `[${value.map((x) => String(x)).join(', ')}]`;
  if (typeof value === 'number') return String(value);
  if (value === null) return 'null';
  return typeof value;
}

/** Throws unless `x` is a finite number. */
export function assertFinite(fn: string, name: string, x: unknown): asserts x is number {
  if (typeof x !== 'number' || !Number.isFinite(x)) {
    throw new TypeError(`${fn}: ${name} must be a finite number, got ${describe(x)}`);
  }
}

/** Throws unless `v` is a tuple of finite numbers, of length `dim` when given. */
export function assertVec(fn: string, name: string, v: unknown, dim?: number): asserts v is Vec {
  if (!Array.isArray(v)) {
    throw new TypeError(`${fn}: ${name} must be a tuple of numbers, got ${describe(v)}`);
  }
  if (dim !== undefined && v.length !== dim) {
    throw new TypeError(`${fn}: ${name} must have ${dim} components, got ${v.length} (${describe(v)})`);
  }
  if (v.length === 0) throw new TypeError(`${fn}: ${name} must not be empty`);
  for (let i = 0; i < v.length; i++) {
    const x = v[i];
    if (typeof x !== 'number' || !Number.isFinite(x)) {
      throw new TypeError(`${fn}: ${name}[${i}] must be a finite number, got ${describe(x)} in ${describe(v)}`);
    }
  }
}

/**
 * @internal True when v is an array of exactly 3 finite numbers, tested without a loop: the
 * common case of the checks (performance). `x − x` is 0 for a finite number, NaN for ±Infinity
 * and NaN.
 */
export function isFiniteVec3(v: unknown): v is Vec3 {
  if (!Array.isArray(v) || v.length !== 3) return false;
  const x: unknown = v[0], y: unknown = v[1], z: unknown = v[2];
  return typeof x === 'number' && typeof y === 'number' && typeof z === 'number' && x - x + (y - y) + (z - z) === 0;
}

/**
 * @internal True when `ray` is `{ origin, direction }` with two finite 3-tuples: the per-call
 * functions' fast check (small, so V8 inlines it); assertLine explains a failure.
 */
export function isFiniteRay(ray: unknown): boolean {
  if (typeof ray !== 'object' || ray === null) return false;
  const r = ray as { origin?: unknown; direction?: unknown };
  return isFiniteVec3(r.origin) && isFiniteVec3(r.direction);
}

/** Throws unless `v` is a 3-tuple of finite numbers. */
export function assertVec3(fn: string, name: string, v: unknown): asserts v is Vec3 {
  if (!isFiniteVec3(v)) assertVec(fn, name, v, 3); // performance: assertVec only to reject, with its message
}

/**
 * Throws unless `line` (a line, ray or segment, the argument `name`) is `{ origin, direction }`
 * with finite tuples of `dim` components (3 unless given): "fn: ray must be { origin, direction }",
 * "fn: first.direction must have 3 components …".
 */
export function assertLine(fn: string, name: string, line: unknown, dim = 3): void {
  if (!line || typeof line !== 'object') throw new TypeError(`${fn}: ${name} must be { origin, direction }`);
  const l = line as { origin?: unknown; direction?: unknown };
  if (dim === 3) {
    assertVec3(fn, `${name}.origin`, l.origin);
    assertVec3(fn, `${name}.direction`, l.direction);
  } else {
    assertVec(fn, `${name}.origin`, l.origin, dim);
    assertVec(fn, `${name}.direction`, l.direction, dim);
  }
}

/**
 * Throws unless `plane` (the argument `name`) is `{ normal, d }` with a finite 3-tuple and a
 * finite number: "fn: plane must be { normal, d }", "fn: second.d must be a finite number …".
 */
export function assertPlane(fn: string, name: string, plane: unknown): void {
  if (!plane || typeof plane !== 'object') throw new TypeError(`${fn}: ${name} must be { normal, d }`);
  const p = plane as { normal?: unknown; d?: unknown };
  assertVec3(fn, `${name}.normal`, p.normal);
  assertFinite(fn, `${name}.d`, p.d);
}

/** True when `row` is a non-empty array of finite numbers (the fast check of assertMatrix). */
function isFiniteRow(row: readonly unknown[]): boolean {
  if (row.length === 0) return false;
  for (let j = 0; j < row.length; j++) {
    const x = row[j];
    if (typeof x !== 'number' || x - x !== 0) return false;
  }
  return true;
}

/** Throws unless `a` and `b` are finite tuples of the same length. */
export function assertSameDim(fn: string, nameA: string, a: unknown, nameB: string, b: unknown): void {
  assertVec(fn, nameA, a);
  assertVec(fn, nameB, b, (a as Vec).length);
}

/** Throws unless `m` is a non-empty rectangular matrix of finite numbers. */
export function assertMatrix(fn: string, name: string, m: unknown): asserts m is Matrix {
  if (!Array.isArray(m) || m.length === 0) {
    throw new TypeError(`${fn}: ${name} must be a non-empty array of rows, got ${describe(m)}`);
  }
  const cols = Array.isArray(m[0]) ? m[0].length : -1;
  for (let i = 0; i < m.length; i++) {
    const row = m[i];
    if (!Array.isArray(row) || row.length !== cols) {
      throw new TypeError(`${fn}: ${name} must be rectangular: row ${i} has ${Array.isArray(row) ? row.length : 'no'} entries, row 0 has ${cols}`);
    }
    // Performance: the argument's name `m[i]` is only built when the row is about to be rejected.
    if (!isFiniteRow(row)) assertVec(fn, `${name}[${i}]`, row);
  }
}

/** Throws unless `m` is a square matrix. */
export function assertSquare(fn: string, name: string, m: unknown): asserts m is Matrix {
  assertMatrix(fn, name, m);
  if (m.length !== m[0].length) {
    throw new TypeError(`${fn}: ${name} must be square, got ${m.length} × ${m[0].length}`);
  }
}
