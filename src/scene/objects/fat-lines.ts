/**
 * Screen-space "fat" line segments (LineSegments2) whose vertex buffer is rewritten in place:
 * a drag writes new coordinates into the same Float32Array and only re-uploads it. The
 * buffer grows (doubling) when more segments are needed; the old geometry is then disposed.
 */
import { DoubleSide, InstancedInterleavedBuffer, InterleavedBufferAttribute, Vector3 } from 'three';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import type { SharedResources } from '../resources';
import { SINGLE_PASS } from './materials';

export class FatLines {
  readonly object: LineSegments2;
  readonly material: LineMaterial;
  private geometry: LineSegmentsGeometry;
  private positions = new Float32Array(0);
  private distances = new Float32Array(0);
  private posBuffer: InstancedInterleavedBuffer | null = null;
  private distBuffer: InstancedInterleavedBuffer | null = null;
  private count = 0;

  constructor(private readonly resources: SharedResources, width = 2.5) {
    this.material = new LineMaterial({ linewidth: width, dashSize: 0.16, gapSize: 0.11, worldUnits: false });
    // The line quads are built in screen space; under the mirrored (left-handed) root three.js
    // flips the front face of meshes, which would cull them. Lines have no back.
    this.material.side = DoubleSide;
    this.material.forceSinglePass = SINGLE_PASS;
    // Every line of the view shares one resolution vector (set by the view before rendering).
    this.material.uniforms.resolution.value = resources.lineResolution;
    this.geometry = new LineSegmentsGeometry();
    this.object = new LineSegments2(this.geometry, this.material);
    this.object.frustumCulled = false;
  }

  /** Colour, opacity and dashing of every segment. */
  style(hex: number, opacity = 1, dashed = false, dashScale = 1): void {
    const m = this.material;
    if (m.color.getHex() !== hex) m.color.setHex(hex);
    const transparent = opacity < 1;
    if (m.transparent !== transparent) {
      m.transparent = transparent;
      m.needsUpdate = true;
    }
    m.opacity = opacity;
    if (m.dashed !== dashed) {
      m.dashed = dashed;
      m.needsUpdate = true;
    }
    m.dashScale = 1 / dashScale;
  }

  setWidth(px: number): void {
    this.material.linewidth = px;
  }

  /** Starts a new set of segments. */
  begin(): void {
    this.count = 0;
  }

  /** Adds the segment a–b. */
  push(a: Vector3, b: Vector3): void {
    this.reserve(this.count + 1);
    const i = this.count * 6;
    const p = this.positions;
    p[i] = a.x; p[i + 1] = a.y; p[i + 2] = a.z;
    p[i + 3] = b.x; p[i + 4] = b.y; p[i + 5] = b.z;
    this.count++;
  }

  /** Adds the polyline through `pts` (closed when `closed`). */
  polyline(pts: readonly Vector3[], closed: boolean, n = pts.length): void {
    for (let i = 0; i + 1 < n; i++) this.push(pts[i], pts[i + 1]);
    if (closed && n > 2) this.push(pts[n - 1], pts[0]);
  }

  /** Uploads the segments added since {@link begin}. */
  end(): void {
    const p = this.positions;
    let run = 0;
    for (let s = 0; s < this.count; s++) {
      const i = s * 6;
      // Dashes continue along connected segments, so dashed polylines look even.
      if (s > 0 && !(p[i] === p[i - 3] && p[i + 1] === p[i - 2] && p[i + 2] === p[i - 1])) run = 0;
      const len = Math.hypot(p[i + 3] - p[i], p[i + 4] - p[i + 1], p[i + 5] - p[i + 2]);
      this.distances[s * 2] = run;
      run += len;
      this.distances[s * 2 + 1] = run;
    }
    if (this.posBuffer) this.posBuffer.needsUpdate = true;
    if (this.distBuffer) this.distBuffer.needsUpdate = true;
    this.geometry.instanceCount = this.count;
    this.object.visible = this.count > 0;
  }

  dispose(): void {
    this.geometry.dispose();
    this.resources.retire(this.material);
  }

  private reserve(n: number): void {
    const cap = this.positions.length / 6;
    if (n <= cap) return;
    let next = Math.max(4, cap);
    while (next < n) next *= 2;
    const pos = new Float32Array(next * 6);
    pos.set(this.positions);
    const dist = new Float32Array(next * 2);
    this.positions = pos;
    this.distances = dist;
    const old = this.geometry;
    const g = new LineSegmentsGeometry();
    this.posBuffer = new InstancedInterleavedBuffer(pos, 6, 1);
    g.setAttribute('instanceStart', new InterleavedBufferAttribute(this.posBuffer, 3, 0));
    g.setAttribute('instanceEnd', new InterleavedBufferAttribute(this.posBuffer, 3, 3));
    this.distBuffer = new InstancedInterleavedBuffer(dist, 2, 1);
    g.setAttribute('instanceDistanceStart', new InterleavedBufferAttribute(this.distBuffer, 1, 0));
    g.setAttribute('instanceDistanceEnd', new InterleavedBufferAttribute(this.distBuffer, 1, 1));
    this.geometry = g;
    this.object.geometry = g;
    old.dispose();
  }
}
