/**
 * The ray tracer (issue 8), built on the math core only: scene data and the default scene,
 * compiling a scene, the ray tree of one pixel, the fast renderer, and the worker pool that
 * renders progressively off the main thread.
 * May import: src/core only.
 */
export * from './types';
export { DEFAULT_SCENE } from './default-scene';
export { compileScene, primaryDirection } from './compile';
export type { CameraFrame, CompiledObject, CompiledScene, CompileResult } from './compile';
export { tracePixel, traceRayTree, colourBytes } from './pixel';
export { renderRegion, RenderBuffers } from './render';
export { offsetOrigin, stepUlps } from './offset';
export { createTracerPool, inProcessWorker, defaultWorkerCount } from './pool';
export type { TracerPool, TracerPoolOptions, TraceProgress, RenderRequest, WorkerLike } from './pool';
export { createTileHandler } from './protocol';
export type { TileRequest, TileResponse, ErrorResponse, WorkerResponse } from './protocol';
