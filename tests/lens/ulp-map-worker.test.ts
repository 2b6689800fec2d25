// The ulp-map worker's answer (src/lens/ulp-map.worker.ts) is pointInPolygonUlpMap's, with the
// map's buffers listed for transfer; a degenerate polygon gives null, misuse an error message.
import { describe, expect, it } from 'vitest';
import { lensInput, pointInPolygonUlpMap } from '../../src/features/lens/lens-states';
import { answer } from '../../src/lens/ulp-map.worker';
import { stateFor } from './support';

describe('the ulp-map worker', () => {
  it('answers with the map of the state, its five buffers to transfer', () => {
    const state = stateFor('point-in-polygon');
    const { reply, transfer } = answer({ id: 7, input: lensInput('point-in-polygon', state), options: { size: 32 } });
    expect(reply.id).toBe(7);
    const map = 'map' in reply ? reply.map! : null;
    const expected = pointInPolygonUlpMap(state, { size: 32 })!;
    expect(map).not.toBeNull();
    expect(map!.wrong).toBe(expected.wrong);
    expect(Array.from(map!.differs)).toEqual(Array.from(expected.differs));
    expect(transfer).toEqual([map!.xs.buffer, map!.ys.buffer, map!.naive.buffer, map!.exact.buffer, map!.differs.buffer]);
  });
  it('null for a polygon without area; an error message for misuse', () => {
    const flat = stateFor('point-in-polygon', { P0: [0, 0], P1: [1, 1], P2: [2, 2], P3: [3, 3], P4: [4, 4] });
    expect(answer({ id: 1, input: lensInput('point-in-polygon', flat), options: {} })).toEqual({ reply: { id: 1, map: null }, transfer: [] });
    const bad = answer({ id: 2, input: lensInput('point-in-polygon', stateFor('point-in-polygon')), options: { size: 0 } });
    expect(bad.reply).toEqual({ id: 2, error: expect.stringMatching(/ulpMap: size/) });
  });
});
