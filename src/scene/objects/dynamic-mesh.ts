/**
 * A triangle soup (positions, normals, colours) rewritten in place on every update, drawn with
 * a draw range; it grows by doubling and then disposes the old geometry. Used for polygons,
 * polyhedra, parallelepipeds and angle sectors, whose vertex count can change with the state.
 */
import { BufferAttribute, BufferGeometry, type Color, type Vector3 } from 'three';

export class DynamicMesh {
  geometry = new BufferGeometry();
  private pos = new Float32Array(0);
  private nor = new Float32Array(0);
  private col = new Float32Array(0);
  private n = 0;
  /** Called when the geometry is replaced (the owner re-assigns it to its meshes). */
  onReplace: (g: BufferGeometry) => void = () => {};

  begin(): void {
    this.n = 0;
  }

  /** Adds one vertex. */
  vertex(p: Vector3, normal: Vector3, color: Color): void {
    this.reserve(this.n + 1);
    const i = this.n * 3;
    this.pos[i] = p.x; this.pos[i + 1] = p.y; this.pos[i + 2] = p.z;
    this.nor[i] = normal.x; this.nor[i + 1] = normal.y; this.nor[i + 2] = normal.z;
    this.col[i] = color.r; this.col[i + 1] = color.g; this.col[i + 2] = color.b;
    this.n++;
  }

  /** Adds the triangle a, b, c with one normal and colour. */
  triangle(a: Vector3, b: Vector3, c: Vector3, normal: Vector3, color: Color): void {
    this.vertex(a, normal, color);
    this.vertex(b, normal, color);
    this.vertex(c, normal, color);
  }

  get vertexCount(): number {
    return this.n;
  }

  end(): void {
    const g = this.geometry;
    for (const name of ['position', 'normal', 'color']) {
      const a = g.getAttribute(name) as BufferAttribute | undefined;
      if (a) {
        a.needsUpdate = true;
        a.clearUpdateRanges();
        a.addUpdateRange(0, this.n * 3);
      }
    }
    g.setDrawRange(0, this.n);
  }

  dispose(): void {
    this.geometry.dispose();
  }

  private reserve(n: number): void {
    const cap = this.pos.length / 3;
    if (n <= cap) return;
    let next = Math.max(24, cap);
    while (next < n) next *= 2;
    const grow = (a: Float32Array) => {
      const b = new Float32Array(next * 3);
      b.set(a);
      return b;
    };
    this.pos = grow(this.pos);
    this.nor = grow(this.nor);
    this.col = grow(this.col);
    const old = this.geometry;
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(this.pos, 3));
    g.setAttribute('normal', new BufferAttribute(this.nor, 3));
    g.setAttribute('color', new BufferAttribute(this.col, 3));
    this.geometry = g;
    old.dispose();
    this.onReplace(g);
  }
}
