/**
 * The room course/package. The package of a course: imsmanifest.xml (SCORM 1.2, 2004), cmi5.xml,
 * the site's file list, the zip (fflate). May import: src/course.
 */
export {};
