/**
 * The room construct/ops. The operation table: one row per operation (its arguments, its result,
 * the core function it calls, its formula's TeX and the words for each of the core's reasons),
 * grouped by subject. May import: src/core and src/construct.
 */
export {};
