/**
 * The declarative picture a demo asks for. Demos return a list of these plain objects, in the
 * notes' (math) coordinates; `src/scene` turns them into three.js objects, reusing objects
 * between frames. No three.js types here, so demos stay testable in Node.
 *
 * 2D demos give 2-tuples; the scene lifts them to z = 0.
 */
import type { Vec, Vec3 } from '../core/types';

/** Named colours of the lab's palette (mapped to hex in the scene; same meaning in every demo). */
export type ColorName =
  | 'input'      // a primary input vector / point (blue)
  | 'input2'     // a second input (orange)
  | 'input3'     // a third input (purple)
  | 'result'     // the thing the topic computes (green)
  | 'helper'     // construction lines (gray)
  | 'hit'        // an intersection point (red)
  | 'ok'         // a passing test (green)
  | 'bad'        // a failing test (red)
  | 'x' | 'y' | 'z' // axis colours
  | 'surface';   // planes, spheres, solids (light blue)

interface Base {
  /** Stable key so the scene can reuse the object between frames; defaults to kind + index. */
  readonly key?: string;
  readonly color?: ColorName;
  /** Text drawn next to the object (use the notes' symbol: "P0", "v", "N"…). */
  readonly label?: string;
  readonly opacity?: number;
  readonly dashed?: boolean;
  /**
   * How the view frames it: true (the default) — what the picture is about, which the view zooms
   * to; 'in-view' — only kept in view (a camera and lights around a scene); false — a backdrop,
   * left out (a ground plane under a scene).
   */
  readonly frame?: boolean | 'in-view';
}

export type Drawable =
  | (Base & { readonly kind: 'arrow'; readonly from: Vec; readonly to: Vec })
  /** A dot; `size` scales the default dot (1 = default, 1.4 = 40 % larger). */
  | (Base & { readonly kind: 'point'; readonly at: Vec; readonly size?: number })
  | (Base & { readonly kind: 'segment'; readonly from: Vec; readonly to: Vec })
  /** An infinite line (or a ray when `ray`), drawn out to the edge of the view. */
  | (Base & { readonly kind: 'line'; readonly origin: Vec; readonly direction: Vec; readonly ray?: boolean })
  /** A filled planar polygon (outline drawn too). */
  | (Base & { readonly kind: 'polygon'; readonly vertices: readonly Vec[] })
  /** A square patch of the plane `normal • P = d`, centred at the point of the plane nearest `center`. */
  | (Base & { readonly kind: 'plane'; readonly normal: Vec3; readonly d: number; readonly center?: Vec3; readonly size?: number })
  | (Base & { readonly kind: 'sphere'; readonly center: Vec3; readonly radius: number })
  | (Base & { readonly kind: 'ellipsoid'; readonly center: Vec3; readonly radii: Vec3 })
  /** A convex polyhedron; `faceColors[i]` overrides the colour of face i. */
  | (Base & {
      readonly kind: 'polyhedron';
      readonly vertices: readonly Vec3[];
      readonly faces: readonly (readonly number[])[];
      readonly faceColors?: readonly (ColorName | undefined)[];
    })
  /** The parallelepiped spanned by u, v, w at `origin`. */
  | (Base & { readonly kind: 'parallelepiped'; readonly origin: Vec3; readonly u: Vec3; readonly v: Vec3; readonly w: Vec3 })
  /** A text label alone. */
  | (Base & { readonly kind: 'label'; readonly at: Vec; readonly text: string })
  /** A right-angle marker at `at` between the directions u and v. */
  | (Base & { readonly kind: 'right-angle'; readonly at: Vec; readonly u: Vec; readonly v: Vec; readonly size?: number })
  /** An angle arc at `at` from direction u to direction v (with an optional label). */
  | (Base & { readonly kind: 'angle'; readonly at: Vec; readonly u: Vec; readonly v: Vec; readonly radius?: number })
  /** An axis triad: three arrows from `origin`, coloured x/y/z, labelled with `labels` (default x, y, z; an empty name: no label). */
  | (Base & {
      readonly kind: 'axes';
      readonly origin: Vec3;
      readonly x: Vec3;
      readonly y: Vec3;
      readonly z: Vec3;
      readonly labels?: readonly [string, string, string];
    })
  /**
   * A picture-in-picture view from a camera at `eye` looking at `lookat` with `up` (topic 12).
   * `near`: the camera's near plane (distance from the eye), e.g. to leave out a frame drawn at the eye.
   */
  | (Base & { readonly kind: 'inset-view'; readonly eye: Vec3; readonly lookat: Vec3; readonly up: Vec3; readonly near?: number });
