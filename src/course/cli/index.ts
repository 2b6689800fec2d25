/**
 * The room course/cli. `npx vector-geometry-lab pack course.json --format scorm12|scorm2004|cmi5`:
 * the command line, in Node. May import: src/course, src/core, src/demos, src/tasks,
 * src/construct.
 */
export {};
