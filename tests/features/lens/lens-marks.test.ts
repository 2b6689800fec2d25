// The lens's marks in the scene (src/features/lens/lens-marks.ts) and its number texts (src/features/lens/lens-panel.ts).
import { describe, expect, it } from 'vitest';
import { ulpMapCell } from '../../../src/lens';
import { lensReport, pointInPolygonUlpMap } from '../../../src/features/lens/lens-states';
import { MARK_PREFIX, verdictMarks } from '../../../src/features/lens/lens-marks';
import { answerWords, errorSize, errorText, fullDigits } from '../../../src/features/lens/lens-words';
import { stateFor, unit } from '../../lens/support';

function farSphere(q: number) {
  const d = unit([1, 2, 3]);
  const w = unit([0, -d[2], d[1]]);
  return stateFor('ray-sphere', { P0: [0, 0, 0], v: d, C: d.map((x, i) => 1e7 * x + q * w[i]), r: 1, method: 'algebraic' });
}

describe('verdictMarks', () => {
  it('nothing when every method is right', () => {
    expect(verdictMarks(lensReport('ray-sphere', stateFor('ray-sphere')), stateFor('ray-sphere'))).toEqual([]);
  });
  it('a false miss is marked at the true hit, one point for the methods wrong there, named in its label', () => {
    const s = farSphere(0.9999);
    const r = lensReport('ray-sphere', s);
    expect(r.verdicts.map((v) => v.kind)).toEqual(['false-miss', 'false-miss']);
    const marks = verdictMarks(r, s);
    expect(marks).toEqual([{ kind: 'point', key: `${MARK_PREFIX}verdict0`, at: r.exact.point, color: 'bad', size: 1.3, label: 'textbook, float32: false miss ✗' }]);
  });
  it('point-in-polygon: a wrong sign is marked at p, in 2D (p on a wrong cell of the ulp map)', () => {
    const base = stateFor('point-in-polygon');
    const map = pointInPolygonUlpMap(base)!;
    const c = map.differs.indexOf(1);
    expect(c).toBeGreaterThanOrEqual(0);
    const s = { ...base, p: ulpMapCell(map, c % map.size, Math.floor(c / map.size)) };
    const r = lensReport('point-in-polygon', s);
    expect(r.verdicts.map((v) => v.method)).toContain('textbook');
    const marks = verdictMarks(r, s);
    expect(marks).toHaveLength(1);
    expect(marks[0]).toMatchObject({ kind: 'point', at: s.p, color: 'bad' });
    expect((marks[0] as { label: string }).label).toMatch(/^textbook(, float32)?: wrong (side|sign)(; .*)? ✗$/);
  });
});

describe('the lens panel\'s number texts', () => {
  it('fullDigits: every digit of a double; float32 in its shortest form; never cleaned', () => {
    expect(fullDigits(0.30000000000000004, 'float64')).toBe('0.30000000000000004');
    expect(fullDigits(-9999999.500000013, 'float64')).toBe('−9999999.500000013');
    expect(fullDigits(Math.fround(0.1), 'float32')).toBe('0.1');
    expect(fullDigits(Math.fround(1 / 3), 'float32')).toBe('0.33333334');
    expect(fullDigits(Math.fround(16777217), 'float32')).toBe('16777216');
    expect(fullDigits(Infinity, 'float64')).toBe('∞');
  });
  it('errorSize keeps tiny errors (the display rule would print 0)', () => {
    expect(errorSize(2.2e-17)).toBe('2.20e−17');
    expect(errorSize(-6.62e-8)).toBe('−6.62e−8');
    expect(errorSize(0)).toBe('0');
    expect(errorSize(12345)).toBe('1.23e4');
    expect(errorSize(1)).toBe('1');
    expect(errorSize(0.030312)).toBe('0.0303');
  });
  it('errorText in ulps and bits lost, of the method\'s own format', () => {
    expect(errorText({ ulps: 0, bitsLost: 0, format: 'float64', ulps64: 0 })).toBe('0 ulps: correctly rounded');
    expect(errorText({ ulps: 1, bitsLost: 1, format: 'float64', ulps64: 1 })).toBe('1 ulp · 1 of 53 bits lost');
    expect(errorText({ ulps: 12797169, bitsLost: 23.609, format: 'float64', ulps64: 12797169 })).toBe('12797169 ulps · 23.6 of 53 bits lost');
    expect(errorText({ ulps: 3, bitsLost: 2, format: 'float32', ulps64: 3 * 2 ** 29 })).toBe('3 ulps (1610612736 float64 ulps) · 2 of 24 bits lost');
    expect(errorText({ ulps: 4.4e18, bitsLost: 61.9, format: 'float64', ulps64: 4.4e18 })).toBe('4.4e18 ulps · all 53 bits lost');
    expect(errorText({ ulps: null, bitsLost: null, format: 'float64', ulps64: null })).toBe('no value to compare');
  });
  it('answerWords drops an answer that only repeats the value', () => {
    expect(answerWords('hit at t = 1.000e+7')).toBe('');
    expect(answerWords('hit at t = 4.5 (the far root: P0 inside)')).toBe('hit at t = 4.5 (the far root: P0 inside)');
    expect(answerWords('miss: no real roots')).toBe('miss: no real roots');
  });
});
