// The worker's side of the tracer (src/trace/protocol.ts): its queue traces one tile per task
// and, between tiles, drops every tile older than the newest generation it has heard of (a
// newer tile or a cancel), answering `dropped` for each — so a stale job stops after the tile
// in hand; the tile handler times its tile.
import { describe, expect, it } from 'vitest';
import { createTileHandler, createTileQueue, DEFAULT_OPTIONS, DEFAULT_SCENE, type TileRequest, type WorkerResponse } from '../../src/trace';

const tile = (generation: number, t: number): TileRequest => ({
  type: 'tile', generation, pass: 0, tile: t, scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: 8, height: 8, x0: 0, y0: t, w: 8, h: 1, ids: false,
});

describe('createTileQueue', () => {
  it('traces one tile per task, and drops stale tiles between tiles', () => {
    const out: WorkerResponse[] = [];
    const tasks: (() => void)[] = [];
    const feed = createTileQueue(createTileHandler(), (r) => out.push(r), (f) => tasks.push(f));
    const answers = () => out.map((r) => `${r.type} ${r.generation}.${r.tile}`);
    feed(tile(1, 0));
    feed(tile(1, 1));
    expect(tasks.length).toBe(1); // one task scheduled, nothing traced yet
    tasks.shift()!();
    expect(answers()).toEqual(['tile 1.0']);
    // A newer render's tile arrives before the next task: the queued stale tile is dropped.
    feed(tile(2, 0));
    expect(answers()).toEqual(['tile 1.0', 'dropped 1.1']);
    feed(tile(1, 2)); // a stale tile still on its way: dropped at once
    expect(answers().at(-1)).toBe('dropped 1.2');
    while (tasks.length) tasks.shift()!();
    expect(answers().at(-1)).toBe('tile 2.0');
    // A cancel drops what is queued, and traces nothing.
    feed(tile(2, 1));
    feed({ type: 'cancel', generation: 3 });
    while (tasks.length) tasks.shift()!();
    expect(answers().slice(-1)).toEqual(['dropped 2.1']);
    expect(out.filter((r) => r.type === 'tile').length).toBe(2);
    const traced = out.find((r) => r.type === 'tile');
    expect(traced && traced.type === 'tile' && traced.ms >= 0 && traced.rays >= 8).toBe(true);
  });
});
