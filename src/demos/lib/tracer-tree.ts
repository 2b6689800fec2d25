/**
 * The ray tree of the ray-tracer demo's picked pixel, taken apart for the picture,
 * the formula panel and the text: the chain of rays (the primary ray, then each reflection ray,
 * SPEC topic 17), each one's candidate hits over the scene's objects (topics 18–24: the smallest
 * t ≥ 0 wins), its normal (topic 11), its shadow rays and what blocks them. The numbers are the
 * tracer's own (src/trace tracePixel); nothing here recomputes a hit.
 */
import { add, dot, isNegligible, length, normalize, scale, sub, type Vec3 } from '../../core';
import type { CameraFrame, CompiledScene } from '../../trace/compile';
import type { RayNode, ShadowRay, TraceScene } from '../../trace/types';
import { intersectObject } from '../../trace/shade';
import type { Drawable } from '../../scene/drawables';
import type { FormulaLine } from '../types';
import { num, numText, pt, ptText, term, vec } from '../format';
import { IMAGE_HEIGHT, IMAGE_WIDTH } from './tracer-scene';

/** The rays of a pixel's tree in order: the primary ray, its reflection, the reflection's reflection… */
export function rayChain(root: RayNode): RayNode[] {
  const out: RayNode[] = [];
  for (let n: RayNode | null = root; n; n = n.reflection) out.push(n);
  return out;
}

/** One object the ray of a step crosses ahead of its origin: its name and t. */
export interface Candidate {
  readonly index: number;
  readonly name: string;
  readonly t: number;
}

/** Every object the ray `origin + t direction` hits at some t ≥ 0 (the core's per-call intersections), nearest first. */
export function candidatesOf(compiled: CompiledScene, node: RayNode): Candidate[] {
  const ray = { origin: node.origin, direction: node.direction };
  const out: Candidate[] = [];
  for (const obj of compiled.objects) {
    const h = intersectObject(obj, ray);
    if (h) out.push({ index: obj.index, name: obj.name, t: h.t });
  }
  return out.sort((a, b) => a.t - b.t);
}

/**
 * The primary ray's image-plane offsets of pixel (x, y): `s_x`, `s_y` such that
 * `v = Vz + s_x Vx + s_y Vy` (as src/trace primaryDirection makes it).
 */
function pixelOffsets(frame: CameraFrame, x: number, y: number): { sx: number; sy: number } {
  const sy = (1 - (2 * (y + 0.5)) / IMAGE_HEIGHT) * frame.tanHalf;
  const sx = ((2 * (x + 0.5)) / IMAGE_WIDTH - 1) * frame.tanHalf * (IMAGE_WIDTH / IMAGE_HEIGHT);
  return { sx, sy };
}

/** A shadow ray that hits its own surface right at its start: the shadow acne of an origin not moved off the surface. */
export function isAcne(node: RayNode, s: ShadowRay): boolean {
  return !!node.hit && !!s.blockedBy && s.blockedBy.index === node.hit.index && isNegligible(s.blockedBy.t, 1);
}

/** Words for what a shadow ray found: "light L1 is seen", "light L2 is blocked by the blue cube"… */
function shadowWords(node: RayNode, s: ShadowRay): string {
  const L = `light L${s.light + 1}`;
  if (!s.facing) return `${L} is behind the surface`;
  if (!s.blockedBy) return `${L} is seen`;
  return isAcne(node, s) ? `${L} is hidden by the surface itself (acne)` : `${L} is blocked by the ${s.blockedBy.name}`;
}

/** N • L̂ at the hit of `node` toward light `l` (L = light − P), or null without a hit. */
function facingCosine(scene: TraceScene, node: RayNode, l: number): number | null {
  if (!node.hit) return null;
  const u = normalize(sub(scene.lights[l].position, node.hit.point));
  return u.kind === 'ok' ? dot(node.hit.normal, u.value) : null;
}

/** The display length of the normal and reflection arrows (the picture's scenes are a few units across). */
const ARROW = 0.7;

function unitArrow(key: string, from: Vec3, dir: Vec3, len: number, color: Drawable['color'], label?: string, frame?: 'in-view'): Drawable[] {
  const u = normalize(dir);
  if (u.kind !== 'ok') return [];
  const to = add(from, scale(u.value, len));
  const d: Drawable = label ? { kind: 'arrow', key, from, to, color, label } : { kind: 'arrow', key, from, to, color };
  return [frame ? { ...d, frame } : d];
}

/**
 * The picture of the tree up to `step`: each ray to its hit (or off to the sky), the hit
 * point, its normal N, its shadow rays (green where the light is reached, red up to what blocks
 * them, dim beyond), and at the last step shown the reflected direction R. Labels only on the
 * last step's parts (so earlier steps do not pile their labels up). The rays reach out to the
 * eye, the lights and the sky: they are only kept in view (frame: 'in-view'); the view zooms to
 * the hits and their normals, in the scene.
 */
export function treeDrawables(scene: TraceScene, nodes: readonly RayNode[], step: number): Drawable[] {
  const out: Drawable[] = [];
  nodes.slice(0, step + 1).forEach((n, k) => {
    const last = k === step;
    const k_ = `tree-${k}`;
    const rayColor = k === 0 ? 'input' : 'input3';
    if (!n.hit) {
      out.push(...unitArrow(`${k_}-sky`, n.origin, n.direction, 2.5, rayColor, last ? 'to the sky' : undefined, 'in-view'));
      out.push({ kind: 'line', key: `${k_}-ray`, origin: n.origin, direction: n.direction, ray: true, color: 'helper', dashed: true, opacity: 0.5, frame: 'in-view' });
      return;
    }
    const P = n.hit.point;
    out.push({ kind: 'segment', key: `${k_}-ray`, from: n.origin, to: P, color: rayColor, frame: 'in-view' });
    out.push({ kind: 'point', key: `${k_}-hit`, at: P, color: 'hit', size: 1.3, ...(last ? { label: `hit ${k}: ${n.hit.name}` } : {}) });
    out.push(...unitArrow(`${k_}-N`, P, n.hit.normal, ARROW, 'result', last ? 'N' : undefined));
    for (const s of n.shadows) {
      if (!s.facing) continue;
      const key = `${k_}-shadow-${s.light}`;
      const light = scene.lights[s.light].position;
      const word = last ? { label: `L${s.light + 1}: ${s.blockedBy ? (isAcne(n, s) ? 'acne ✗' : 'blocked ✗') : 'lit ✓'}` } : {};
      if (!s.blockedBy) {
        out.push({ kind: 'segment', key, from: s.origin, to: light, color: 'ok', dashed: true, frame: 'in-view', ...word });
        continue;
      }
      const at = add(s.origin, scale(s.direction, s.blockedBy.t));
      // Red up to the blocker (a mark for acne, blocked where it starts), dim beyond, where the
      // label goes (away from the hit point's own labels).
      if (length(sub(at, s.origin)) > 0) out.push({ kind: 'segment', key, from: s.origin, to: at, color: 'bad', frame: 'in-view' });
      else out.push({ kind: 'point', key, at, color: 'bad', size: 0.8 });
      out.push({ kind: 'segment', key: `${key}-beyond`, from: at, to: light, color: 'bad', dashed: true, opacity: 0.3, frame: 'in-view', ...word });
    }
    if (last && n.reflection) out.push(...unitArrow(`${k_}-R`, P, n.reflection.direction, ARROW * 1.4, 'input3', 'R'));
  });
  return out;
}

/** The normal's formula for the kind of object hit (SPEC topics 11, 18–24). */
function normalFormula(kind: string, face: number | undefined): string {
  switch (kind) {
    case 'sphere': return 'N = \\dfrac{P - C}{|P - C|}';
    case 'ellipsoid': return 'N \\parallel \\left(\\tfrac{x - c_x}{a^2}, \\tfrac{y - c_y}{b^2}, \\tfrac{z - c_z}{c^2}\\right)';
    case 'plane': return 'N = \\dfrac{n}{|n|}';
    case 'polygon': return 'N \\parallel (p_1 - p_0) \\times (p_2 - p_1)';
    default: return `N \\parallel (p_1 - p_0) \\times (p_2 - p_1) \\text{ of face } ${face ?? 0}`;
  }
}

const text = (s: string) => `\\text{${s.replace(/[{}\\]/g, '')}}`;

/** What the formula panel shows for step `k` of the tree: the ray, its hit, N, each light, the lighting, R and the colour. */
export function stepLines(
  scene: TraceScene, compiled: CompiledScene, nodes: readonly RayNode[], k: number, pixel: readonly [number, number],
  options: { readonly depth: number; readonly offsetOrigins: boolean },
): FormulaLine[] {
  const n = nodes[k];
  const out: FormulaLine[] = [];
  if (k === 0) {
    const { sx, sy } = pixelOffsets(compiled.frame, pixel[0], pixel[1]);
    out.push({
      symbolic: 'v = V_z + s_x V_x + s_y V_y',
      substituted: `(x, y) = (${pixel[0]}, ${pixel[1]}):\\ s_x = ${num(sx)},\\ s_y = ${num(sy)}`,
      result: `P_0 = \\text{eye} = ${pt(n.origin)},\\ v = ${vec(n.direction)}`,
    });
  } else {
    out.push({
      symbolic: `P_0 = P_{${k - 1}}${options.offsetOrigins ? ' + \\varepsilon N' : ''},\\quad v = R_{${k - 1}}`,
      substituted: options.offsetOrigins ? '\\text{moved off the surface (Wächter–Binder)}' : '\\text{not moved: acne}',
      result: `P_0 = ${pt(n.origin)},\\ v = ${vec(n.direction)}`,
    });
  }
  const cands = candidatesOf(compiled, n);
  out.push({
    symbolic: 't = \\min \\{ t_i \\ge 0 \\}',
    substituted: cands.length ? cands.map((c) => `${text(c.name)}\\ ${num(c.t)}`).join(',\\ ') : '\\text{no object ahead}',
    result: n.hit ? `${text(n.hit.name)}:\\ t = ${num(n.hit.t)},\\ P = ${pt(n.hit.point)}` : '\\text{no hit: the sky colour}',
  });
  const hit = n.hit;
  if (!hit) return out;
  out.push({
    symbolic: normalFormula(hit.kind, hit.face),
    substituted: '\\text{unit, turned to face the ray: } N \\bullet v \\le 0',
    result: `N = ${vec(hit.normal)}`,
  });
  for (const s of n.shadows) {
    const i = s.light + 1;
    const cos = facingCosine(scene, n, s.light);
    const L = sub(scene.lights[s.light].position, hit.point);
    let result: string;
    if (!s.facing) result = '\\le 0:\\ \\text{the light is behind the surface}';
    else if (isAcne(n, s)) result = `\\text{shadow ray hits its own surface at } s \\approx 0:\\ \\text{acne}`;
    else if (s.blockedBy) result = `\\text{blocked by the } ${text(s.blockedBy.name)} \\text{ at } s = ${num(s.blockedBy.t)}`;
    else result = `\\text{reaches } L_${i}:\\ I_${i} \\max(0, N \\bullet \\hat L_${i}) = ${num(s.lambert)}`;
    out.push({
      symbolic: `L_${i} = \\text{light}_${i} - P,\\quad P + s L_${i},\\ 0 \\le s < 1`,
      substituted: `L_${i} = ${vec(L)},\\ N \\bullet \\hat L_${i} = ${num(cos ?? 0)}`,
      result,
    });
  }
  const lit = n.shadows.filter((s) => s.lambert > 0).map((s) => num(s.lambert));
  out.push({
    symbolic: '\\ell = a + \\textstyle\\sum_i I_i \\max(0, N \\bullet \\hat L_i)',
    substituted: [num(scene.ambient), ...lit].join(' + '),
    result: `\\ell = ${num(n.lighting)}`,
  });
  const obj = scene.objects[hit.index];
  const kR = obj.material.reflectivity;
  if (n.reflection) {
    const vn = dot(n.direction, hit.normal);
    out.push({
      symbolic: 'R = L - 2 (L \\bullet N) N,\\quad L = v',
      substituted: `${vec(n.direction)} - 2 \\cdot ${term(vn)}\\, ${vec(hit.normal)}`,
      result: `R = ${vec(n.reflection.direction)}`,
    });
  } else {
    out.push({
      symbolic: 'R = L - 2 (L \\bullet N) N',
      result: kR > 0 ? `\\text{not traced: depth } ${options.depth} \\text{ reached}` : '\\text{not traced: the surface is matte}',
    });
  }
  const c = obj.material.colour;
  out.push({
    symbolic: n.reflection ? 'c = (1 - k)\\, \\ell\\, \\text{albedo} + k\\, c_R' : 'c = \\ell\\, \\text{albedo}',
    substituted: n.reflection
      ? `k = ${num(kR)},\\ \\text{albedo} = ${pt(c)},\\ c_R = ${pt(n.reflection.colour)}`
      : `${num(n.lighting)} \\cdot ${pt(c)}`,
    result: `c = ${pt(n.colour)}`,
  });
  return out;
}

/** The tree in words, for describe(): each ray's hit and its shadow rays, bounce by bounce, in one sentence. */
export function treeText(nodes: readonly RayNode[]): string {
  const parts = nodes.map((n, k) => {
    const what = k === 0 ? 'its primary ray' : `reflection ${k}`;
    if (!n.hit) return `${what} hits nothing and brings back the sky colour`;
    const shadows = n.shadows.map((s) => shadowWords(n, s)).join(' and ');
    return `${what} hits the ${n.hit.name} at t = ${numText(n.hit.t)}, P = ${ptText(n.hit.point)}, where ${shadows}`;
  });
  const text = `${parts.join('; ')}.`;
  return text[0].toUpperCase() + text.slice(1);
}
