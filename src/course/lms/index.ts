/**
 * The room course/lms. The LMS runtimes, each over the window or fetch it is given: finding a
 * SCORM API, reporting scores, statuses, suspend data and interactions; cmi5's launch, token,
 * LaunchData and statements in the order the spec requires. May import: src/course.
 */
export {};
