/**
 * The ray tracer, built on the math core only: scene data and the default scene,
 * compiling a scene, the ray tree of one pixel, the fast renderer, and the worker pool that
 * renders progressively off the main thread, with its pass planner, cost model and display rule.
 * May import: src/core only.
 */
export * from './types';
export { DEFAULT_SCENE } from './default-scene';
export { compileScene, primaryDirection } from './compile';
export type { CameraFrame, CompiledObject, CompiledScene, CompileResult } from './compile';
export { tracePixel, traceRayTree, colourBytes } from './pixel';
export { renderRegion, RenderBuffers } from './render';
export { offsetOrigin, stepUlps } from './offset';
export { createTracerPool, inProcessWorker, defaultWorkerCount, DEPTH } from './pool';
export type { TracerPool, TracerPoolOptions, TraceProgress, RenderRequest, WorkerLike } from './pool';
export { createTileHandler, createTileQueue } from './protocol';
export type { TileRequest, CancelRequest, WorkerRequest, TileResponse, ErrorResponse, DroppedResponse, WorkerResponse } from './protocol';
export { planPasses, planInstantPass, previewOptions, bandRows, scaledSize, SCALES, INSTANT_SCALES, BAND_MS, MAX_BANDS } from './passes';
export type { PassSpec, PlanInput, InstantInput } from './passes';
export { INITIAL_COSTS, costKey, msPerPixel, predictPassMs, recordBand, recordPass } from './cost';
export type { CostModel } from './cost';
export { mayShow } from './display';
export type { PassPicture } from './display';
export { createProgressiveTracer, FIRST_PASS_BUDGET_MS, GATE_TIMEOUT_MS, INSTANT_BUDGET_MS, INSTANT_PROBE_EVERY } from './progressive';
export type { ProgressiveTracer, ProgressiveOptions } from './progressive';
