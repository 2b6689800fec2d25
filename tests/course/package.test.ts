import { strFromU8, unzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { findDemo } from '../../src/demos/registry';
import type { Course } from '../../src/course/format';
import { cmi5CourseStructure, scorm12Manifest, scorm2004Manifest } from '../../src/course/package/manifests';
import { isSafePath, readSiteList } from '../../src/course/package/site-files';
import { escapeXml } from '../../src/course/package/xml';
import { zipCourse } from '../../src/course/package/zip';
import { parseCourseData } from '../../src/course/parse';

function makeCourse(title: string, passingScore: number | null = 0.8): Course {
  const r = parseCourseData({
    format: 'vector-geometry-lab-course', version: 1, id: 'x-1', title, description: 'A & B <c>', passingScore,
    steps: [{ text: 'Hi', demo: 'dot-product', task: 'perpendicular' }],
  }, { findDemo });
  if (r.kind !== 'ok') throw new Error(r.errors.join('\n'));
  return r.course;
}

describe('the manifests', () => {
  const hostile = 'Vectors <&> "quotes" \'apos\' </title><script>alert(1)</script> ]]>';
  it('escape XML special characters of titles, in every format', () => {
    const course = makeCourse(hostile);
    for (const xml of [scorm12Manifest(course, ['course.html']), scorm2004Manifest(course, ['course.html']), cmi5CourseStructure(course)]) {
      expect(xml).not.toContain('<script>');
      expect(xml).not.toContain('</title><');
      expect(xml).toContain('Vectors &lt;&amp;&gt; &quot;quotes&quot; &apos;apos&apos; &lt;/title&gt;&lt;script&gt;alert(1)&lt;/script&gt; ]]&gt;');
    }
    expect(escapeXml('a\u0001b\uD800c')).toBe('abc');
  });

  it('carry the passing score as each format wants it', () => {
    const course = makeCourse('T', 0.8);
    expect(scorm12Manifest(course, [])).toContain('<adlcp:masteryscore>80</adlcp:masteryscore>');
    expect(scorm12Manifest(course, [])).toContain('adlcp:scormtype="sco" href="course.html"');
    expect(scorm2004Manifest(course, [])).toContain('<imsss:minNormalizedMeasure>0.8</imsss:minNormalizedMeasure>');
    expect(scorm2004Manifest(course, [])).toContain('<schemaversion>2004 4th Edition</schemaversion>');
    expect(cmi5CourseStructure(course)).toContain('moveOn="CompletedAndPassed" masteryScore="0.8"');
    const none = makeCourse('T', null);
    expect(scorm12Manifest(none, [])).not.toContain('masteryscore');
    expect(cmi5CourseStructure(none)).toContain('moveOn="Completed" launchMethod');
  });
});

describe('zipCourse', () => {
  const site = new Map([['course.html', new TextEncoder().encode('<!doctype html>')], ['assets/a-1.js', new TextEncoder().encode('x')], ['assets/f.woff2', new Uint8Array([1, 2, 3])]]);
  it('holds the site, course.json and the manifest listing every file; the same input gives the same bytes', () => {
    const course = makeCourse('T');
    const zip = zipCourse(course, '{"a":1}', site, 'scorm2004');
    const files = unzipSync(zip);
    expect(Object.keys(files)).toEqual(['imsmanifest.xml', 'course.html', 'assets/a-1.js', 'assets/f.woff2', 'course.json']);
    expect(strFromU8(files['course.json'])).toBe('{"a":1}');
    for (const f of ['course.html', 'assets/a-1.js', 'assets/f.woff2', 'course.json']) expect(strFromU8(files['imsmanifest.xml'])).toContain(`<file href="${f}"/>`);
    expect(zipCourse(course, '{"a":1}', site, 'scorm2004')).toEqual(zip);
    expect(Object.keys(unzipSync(zipCourse(course, '{}', site, 'cmi5')))[0]).toBe('cmi5.xml');
  });

  it('refuses site paths that leave the package or shadow its own files', () => {
    const course = makeCourse('T');
    expect(() => zipCourse(course, '{}', new Map([['../evil.js', new Uint8Array()]]), 'cmi5')).toThrow(/not a plain relative path/);
    expect(() => zipCourse(course, '{}', new Map([['course.json', new Uint8Array()]]), 'cmi5')).toThrow(/writes itself/);
    for (const p of ['/abs', 'a/../b', 'a\\b', '.hidden', 'a//b', 'C:x']) expect(isSafePath(p), p).toBe(false);
    expect(readSiteList({ format: 'vector-geometry-lab-course-files', version: 1, files: ['course.html', '../x'] })).toBeNull();
    expect(readSiteList({ format: 'vector-geometry-lab-course-files', version: 1, files: ['course.html'] })?.files).toEqual(['course.html']);
  });
});
