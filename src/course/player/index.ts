/**
 * The room course/player. The course page (course.html): the steps one at a time with their demos
 * and tasks, progress, resume, the summary, Download for your LMS. It reaches the lab through
 * lab-port.ts only. May import: src/util, src/course, src/core, src/demos, src/tasks, src/construct and
 * src/lib.
 */
export {};
