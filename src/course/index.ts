/**
 * The room course. A course in a zip: the course file (format.ts, parse.ts), the student's
 * progress and its saved form, the LMS runtimes (course/lms: SCORM 1.2, SCORM 2004, cmi5), the
 * packages' manifests and zip (course/package); course/player is the course page and course/cli
 * the `pack` command. May import: src/core, src/demos, src/tasks, src/construct (course/player
 * also src/lib: it mounts labs like any page).
 */
export {};
