/**
 * The tracer's default scene: a ground plane, two spheres (one a mirror), an
 * ellipsoid, a standing convex pentagon and a cube turned on its corner, two point lights, and a
 * camera looking at them. Plain data: the demo's state, the bench and the tests start from it.
 */
import type { TraceScene } from './types';

/** A cube of half-side 0.6 centred at (1.9, 0.75, −0.6), turned 35° about y (8 vertices, 6 faces). */
const cube = (() => {
  const c = [1.9, 0.75, -0.6], h = 0.6, a = (35 * Math.PI) / 180;
  const cos = Math.cos(a), sin = Math.sin(a);
  const vertices = [0, 1, 2, 3, 4, 5, 6, 7].map((i) => {
    const x = (i & 1 ? h : -h), y = (i & 2 ? h : -h), z = (i & 4 ? h : -h);
    return [c[0] + x * cos + z * sin, c[1] + y, c[2] - x * sin + z * cos] as const;
  });
  // Vertex index = x + 2y + 4z bits; faces counter-clockwise seen from outside.
  const faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  return { vertices, faces };
})();

/** A regular pentagon standing upright at x = −2.6 … −1.2, facing the camera a little turned. */
const pentagon = [0, 1, 2, 3, 4].map((i) => {
  const a = Math.PI / 2 + (2 * Math.PI * i) / 5;
  return [-2.2 + 0.75 * Math.cos(a) * 0.9, 1.15 + 0.75 * Math.sin(a), -1.4 + 0.75 * Math.cos(a) * 0.44] as const;
});

export const DEFAULT_SCENE: TraceScene = {
  camera: { eye: [0, 2.2, 7.5], lookat: [0, 0.8, 0], up: [0, 1, 0], fov: 45 },
  lights: [
    { position: [-4, 6, 5], intensity: 0.8 },
    { position: [5, 4, 2], intensity: 0.45 },
  ],
  sky: [0.55, 0.7, 0.9],
  ambient: 0.15,
  objects: [
    { kind: 'plane', id: 'ground', name: 'ground plane', normal: [0, 1, 0], d: 0, material: { colour: [0.75, 0.75, 0.7], reflectivity: 0.1 } },
    { kind: 'sphere', id: 'sphere-red', name: 'red sphere', center: [-0.9, 0.8, 0.4], radius: 0.8, material: { colour: [0.85, 0.2, 0.18], reflectivity: 0 } },
    { kind: 'sphere', id: 'sphere-mirror', name: 'mirror sphere', center: [0.6, 0.6, -1.3], radius: 0.6, material: { colour: [0.9, 0.9, 0.9], reflectivity: 0.8 } },
    { kind: 'ellipsoid', id: 'ellipsoid', name: 'green ellipsoid', center: [2.1, 0.45, 1.1], radii: [0.8, 0.45, 0.5], material: { colour: [0.2, 0.65, 0.3], reflectivity: 0.05 } },
    { kind: 'polygon', id: 'pentagon', name: 'yellow pentagon', vertices: pentagon, material: { colour: [0.95, 0.8, 0.2], reflectivity: 0 } },
    { kind: 'polyhedron', id: 'cube', name: 'blue cube', vertices: cube.vertices, faces: cube.faces, material: { colour: [0.25, 0.4, 0.85], reflectivity: 0.2 } },
  ],
};
