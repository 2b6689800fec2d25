/**
 * The ray tracer's data: a scene as plain, JSON-serialisable data (so a demo's state
 * round-trips through the URL), the tracing options, and the ray tree of one pixel.
 *
 * Conventions: the world is right-handed; a ray is `P = P0 + t v` (SPEC part IV), v not
 * necessarily of unit length; colours are linear RGB triples in [0, 1] (1 = full intensity).
 */
import type { Vec3 } from '../core';

/** An RGB colour, each channel in [0, 1]. */
export type Colour = readonly [number, number, number];

/** How a surface looks: its colour (the Lambert albedo) and how much it mirrors (0 … 1). */
export interface Material {
  readonly colour: Colour;
  /** 0 = matte, 1 = a perfect mirror; the local (Lambert) colour is weighted by 1 − reflectivity. */
  readonly reflectivity: number;
}

/** What every scene object has: a stable id (for the object-id buffer and the UI), a name, a material. */
interface ObjectBase {
  readonly id: string;
  readonly name: string;
  readonly material: Material;
}

/** A sphere (SPEC topics 18, 19). */
export interface SphereObject extends ObjectBase {
  readonly kind: 'sphere';
  readonly center: Vec3;
  readonly radius: number;
}

/** An axis-aligned ellipsoid: centre and half-axes along x, y, z (SPEC topic 20). */
export interface EllipsoidObject extends ObjectBase {
  readonly kind: 'ellipsoid';
  readonly center: Vec3;
  readonly radii: Vec3;
}

/** The plane `normal • P = d` (SPEC topics 10, 21); seen from both sides. */
export interface PlaneObject extends ObjectBase {
  readonly kind: 'plane';
  readonly normal: Vec3;
  readonly d: number;
}

/** A convex polygon, its vertices in order (SPEC topics 15, 22); seen from both sides. */
export interface PolygonObject extends ObjectBase {
  readonly kind: 'polygon';
  readonly vertices: readonly Vec3[];
}

/** A convex polyhedron, faces counter-clockwise seen from outside (SPEC topics 11, 16, 24). */
export interface PolyhedronObject extends ObjectBase {
  readonly kind: 'polyhedron';
  readonly vertices: readonly Vec3[];
  readonly faces: readonly (readonly number[])[];
}

export type SceneObject = SphereObject | EllipsoidObject | PlaneObject | PolygonObject | PolyhedronObject;

/** A point light: white, of the given intensity (1 = full Lambert brightness head on). */
export interface PointLight {
  readonly position: Vec3;
  readonly intensity: number;
}

/** The camera: eye, lookat and up (SPEC topic 12) and the vertical field of view in degrees. */
export interface Camera {
  readonly eye: Vec3;
  readonly lookat: Vec3;
  readonly up: Vec3;
  readonly fov: number;
}

/** A scene for the tracer: plain data, JSON-serialisable. */
export interface TraceScene {
  readonly camera: Camera;
  readonly lights: readonly PointLight[];
  readonly objects: readonly SceneObject[];
  /** The colour of a ray that hits nothing. */
  readonly sky: Colour;
  /** The light every surface gets regardless of the lights (0 … 1), so shadows are not black. */
  readonly ambient: number;
}

/** How to trace. */
export interface TraceOptions {
  /** Reflection bounces after the primary ray, 0 … 4. */
  readonly depth: number;
  /** Shadow rays to each light (false: every light is seen, as in `tracer.primaryRaysPerSecond`). */
  readonly shadows: boolean;
  /**
   * Offset secondary ray origins off the surface (Wächter & Binder, offset.ts). false shows the
   * shadow acne: rays that start exactly on the rounded hit point hit their own surface.
   */
  readonly offsetOrigins: boolean;
}

/** The default options: two bounces, shadows, offset origins. */
export const DEFAULT_OPTIONS: TraceOptions = { depth: 2, shadows: true, offsetOrigins: true };

/** What a ray hit: the object, where (t, P) and the unit normal there, facing the ray. */
export interface RayHit {
  /** Index of the object in `scene.objects` (also the object-id buffer's value). */
  readonly index: number;
  readonly id: string;
  readonly name: string;
  readonly kind: SceneObject['kind'];
  readonly t: number;
  readonly point: Vec3;
  /** The outward normal (SPEC topic 11), unit length, turned to face the ray (N • v ≤ 0). */
  readonly normal: Vec3;
  /** The polyhedron's face hit. */
  readonly face?: number;
}

/** A shadow ray from a hit point toward one light: `P0 + t v`, the light at t = 1. */
export interface ShadowRay {
  readonly light: number;
  readonly origin: Vec3;
  readonly direction: Vec3;
  /** The light is on the side the normal faces (N • L > 0); otherwise no shadow ray is traced. */
  readonly facing: boolean;
  /** What blocks the light (the nearest hit with 0 ≤ t < 1), or null when the light is seen. */
  readonly blockedBy: { readonly index: number; readonly id: string; readonly name: string; readonly t: number } | null;
  /** `intensity · N • L̂` when seen (its share of the Lambert term), else 0. */
  readonly lambert: number;
}

/** One ray of a pixel's ray tree and everything that followed from it. */
export interface RayNode {
  /** 0 for the primary ray, 1 for the first reflection, … */
  readonly depth: number;
  readonly origin: Vec3;
  readonly direction: Vec3;
  /** null: the ray hits nothing and returns the sky colour. */
  readonly hit: RayHit | null;
  readonly shadows: readonly ShadowRay[];
  /** `ambient + Σ lambert`: the light the surface gets. */
  readonly lighting: number;
  /** The reflected ray `R = L − 2 (L • N) N` (SPEC topic 17), traced when the surface reflects and depth remains. */
  readonly reflection: RayNode | null;
  /** The colour this ray brings back. */
  readonly colour: Colour;
}

/** The ray tree of one pixel, and the pixel's colour as the renderer writes it. */
export interface PixelTrace {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
  readonly ray: RayNode;
  /** The RGBA bytes of the pixel (the same as the rendered image's). */
  readonly rgba: readonly [number, number, number, number];
}

/** An RGBA image (as ImageData's `data`) and, optionally, which object each pixel sees. */
export interface TracedImage {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8ClampedArray;
  /** Per pixel, the index of the object the primary ray hits (−1: the sky). */
  readonly ids?: Int32Array;
}
