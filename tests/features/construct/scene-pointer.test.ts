// The pointer's ray and what lies under it (src/features/construct/ui/scene-pointer.ts), with a fake
// view: the camera looks down −y from y = 10 onto the ground y = 0 (50 px per unit, the origin at
// (400, 300)). Each query asks the view for the ray once; without a view there is nothing under it.
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../../src/core/types';
import type { Drawable } from '../../../src/scene/drawables';
import type { LabCore } from '../../../src/shell/lab/lab-types';
import { drawableKey } from '../../../src/features/construct/drawables';
import { ScenePointer } from '../../../src/features/construct/ui/scene-pointer';
import type { ConstructSession } from '../../../src/features/construct/ui/session';
import type { ToolController } from '../../../src/features/construct/ui/tool-controller';

class Scratch {
  constructor(public x = 0, public y = 0, public z = 0) {}
  clone(): Scratch { return new Scratch(this.x, this.y, this.z); }
  set(x: number, y: number, z: number): Scratch { this.x = x; this.y = y; this.z = z; return this; }
}

function setup(withView = true, snap = 0) {
  const rays: [number, number][] = [];
  const view = {
    camera: { position: new Scratch(0, 10, 0) },
    mode: { upAxis: 1 as const },
    canvas: {},
    rayFromClient(x: number, y: number) {
      rays.push([x, y]);
      return { origin: new Scratch((x - 400) / 50, 10, (y - 300) / 50), direction: new Scratch(0, -1, 0) };
    },
    toClient: (p: Scratch) => ({ x: 400 + 50 * p.x, y: 300 + 50 * p.z, visible: p.y < 10 }),
  };
  const drawables: Drawable[] = [
    { kind: 'point', key: drawableKey('P'), at: [1, 0, 1] },
    { kind: 'sphere', key: drawableKey('S'), center: [-4, 0, 0], radius: 1 },
  ];
  const lab = {
    root: new EventTarget(),
    stage: { view: withView ? view : null, drag: { snap } },
    snapshot: { drawables },
    options: {},
  } as unknown as LabCore;
  const session = { construction: { dimension: 3 }, shown: true, evaluation: new Map() } as unknown as ConstructSession;
  const pointer = new ScenePointer(lab, session, {} as ToolController);
  return { pointer, rays };
}

describe('ScenePointer', () => {
  it('groundAt: where the view’s ray meets the ground, rounded (to 0.1, or the snap step)', () => {
    const { pointer, rays } = setup();
    expect(pointer.groundAt(400 + 50 * 1.23, 300 + 50 * -2.06)).toEqual<Vec3>([1.2, 0, -2.1]);
    expect(rays).toEqual([[400 + 50 * 1.23, 300 + 50 * -2.06]]);
    expect(setup(true, 0.5).pointer.groundAt(400 + 50 * 1.23, 300)).toEqual<Vec3>([1, 0, 0]);
  });

  it('hitsAt: the objects under the view’s ray, best first, with the place on a surface', () => {
    const { pointer, rays } = setup();
    expect(pointer.hitsAt(450, 350).map((h) => h.id)).toEqual(['P']);
    const onSphere = pointer.hitsAt(400 - 200, 300);
    expect(onSphere[0]).toMatchObject({ id: 'S', tier: 2, distance: 9 });
    expect(onSphere[0].place).toEqual([-4, 1, 0]);
    expect(pointer.hitsAt(400, 300)).toEqual([]);
    expect(rays).toHaveLength(3);
  });

  it('without a view: no hits, no ground', () => {
    const { pointer } = setup(false);
    expect(pointer.hitsAt(400, 300)).toEqual([]);
    expect(pointer.groundAt(400, 300)).toBeNull();
  });
});
