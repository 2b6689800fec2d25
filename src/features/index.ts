/**
 * The room features. The optional parts of a lab, each beside its pure room: features/tasks (the
 * task bar, the picker, the task machine), features/lens (the precision lens's panel),
 * features/tracer (the traced image), features/construct (Construct mode). The shell imports none
 * of them; the surfaces assemble a lab with them (src/surfaces/features.ts). May import: src/util,
 * src/core, src/scene, src/demos, src/trace, src/lens, src/tasks, src/construct, src/shell.
 */
export {};
