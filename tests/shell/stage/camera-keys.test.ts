// The camera's keys (src/shell/stage/camera-keys.ts): which key does what, and what is said.
import { describe, expect, it } from 'vitest';
import { cameraCommand, cameraCommandText, cameraKeysText } from '../../../src/shell/stage/camera-keys';

const key = (k: string, mods: Partial<{ shiftKey: boolean; ctrlKey: boolean; metaKey: boolean; altKey: boolean }> = {}) =>
  ({ key: k, shiftKey: false, ctrlKey: false, metaKey: false, altKey: false, ...mods });

describe('camera keys', () => {
  it('arrows orbit in 3D, pan with Shift, and pan in 2D', () => {
    expect(cameraCommand(key('ArrowLeft'), 3)).toEqual({ kind: 'orbit', dx: -1, dy: 0 });
    expect(cameraCommand(key('ArrowUp'), 3)).toEqual({ kind: 'orbit', dx: 0, dy: 1 });
    expect(cameraCommand(key('ArrowDown', { shiftKey: true }), 3)).toEqual({ kind: 'pan', dx: 0, dy: -1 });
    expect(cameraCommand(key('ArrowRight'), 2)).toEqual({ kind: 'pan', dx: 1, dy: 0 });
  });

  it('+ / = zoom in, − / - zoom out, 0 / F / Home fit', () => {
    for (const k of ['+', '=']) expect(cameraCommand(key(k), 3)).toEqual({ kind: 'zoom', steps: 1 });
    for (const k of ['-', '_', '−']) expect(cameraCommand(key(k), 2)).toEqual({ kind: 'zoom', steps: -1 });
    for (const k of ['0', 'f', 'F', 'Home']) expect(cameraCommand(key(k), 3)).toEqual({ kind: 'fit' });
  });

  it('leaves undo / redo and other keys alone', () => {
    expect(cameraCommand(key('z', { ctrlKey: true }), 3)).toBeNull();
    expect(cameraCommand(key('ArrowLeft', { metaKey: true }), 3)).toBeNull();
    expect(cameraCommand(key('ArrowLeft', { altKey: true }), 3)).toBeNull();
    for (const k of ['x', 'y', 'z', 'Tab', 'Enter', 'PageUp', ' ']) expect(cameraCommand(key(k), 3)).toBeNull();
  });

  it('says what happened, and documents the keys per dimension', () => {
    expect(cameraCommandText({ kind: 'orbit', dx: -1, dy: 0 })).toBe('Orbited left');
    expect(cameraCommandText({ kind: 'pan', dx: 0, dy: 1 })).toBe('Panned up');
    expect(cameraCommandText({ kind: 'zoom', steps: -1 })).toBe('Zoomed out');
    expect(cameraCommandText({ kind: 'fit' })).toBe('View framed to fit everything');
    expect(cameraKeysText(3)).toContain('arrow keys orbit');
    expect(cameraKeysText(2)).toContain('arrow keys pan');
  });
});
