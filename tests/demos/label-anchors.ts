// Shared by the label tests (not a test file itself): where the scene anchors each drawable's
// label (src/scene/objects: an arrow at its tip, a segment at its middle, a point at itself, a
// polygon or polyhedron at its vertex average, a plain label at its point…), in 3D.
import type { Drawable } from '../../src/scene/drawables';

export interface Anchor {
  readonly key: string;
  readonly text: string;
  readonly at: readonly [number, number, number];
}

const lift = (v: readonly number[]): [number, number, number] => [v[0], v[1], v[2] ?? 0];

function average(vs: readonly (readonly number[])[]): [number, number, number] {
  const c: [number, number, number] = [0, 0, 0];
  for (const v of vs) lift(v).forEach((x, i) => (c[i] += x / vs.length));
  return c;
}

/** The anchor of a drawable's label, or null for kinds whose label sits elsewhere (lines, planes, angles, quadrics). */
function anchorOf(d: Drawable): [number, number, number] | null {
  switch (d.kind) {
    case 'arrow': return lift(d.to);
    case 'point': return lift(d.at);
    case 'label': return lift(d.at);
    case 'segment': return average([d.from, d.to]);
    case 'polygon': return average(d.vertices);
    case 'polyhedron': return average(d.vertices);
    case 'axes': return lift(d.origin);
    default: return null;
  }
}

/** Every labelled drawable with a known anchor. */
export function labelAnchors(drawables: readonly Drawable[]): Anchor[] {
  const out: Anchor[] = [];
  drawables.forEach((d, i) => {
    const text = d.kind === 'label' ? d.text || d.label : d.label;
    const at = anchorOf(d);
    if (text && at) out.push({ key: d.key ?? `${d.kind}-${i}`, text, at });
  });
  return out;
}
