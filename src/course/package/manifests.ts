/**
 * The files that tell an LMS what a package is: imsmanifest.xml for SCORM 1.2 and SCORM 2004
 * (4th edition) — one organization, one item, one SCO launching course.html, every file of the
 * package listed — and cmi5.xml for cmi5 (one course, one AU). Titles and descriptions are
 * escaped (xml.ts); the passing score becomes SCORM 1.2's masteryscore, SCORM 2004's
 * minNormalizedMeasure, cmi5's masteryScore.
 */
import type { Course } from '../format';
import { escapeXml, xmlId } from './xml';

/** The page an LMS launches; with no query it reads course.json beside it. */
export const LAUNCH_PAGE = 'course.html';

/** The packaging formats. */
export type PackFormat = 'scorm12' | 'scorm2004' | 'cmi5';

/** The formats in words, for messages. */
export const FORMAT_NAMES: Readonly<Record<PackFormat, string>> = { scorm12: 'SCORM 1.2', scorm2004: 'SCORM 2004 (4th edition)', cmi5: 'cmi5' };

function fileList(files: readonly string[]): string {
  return files.map((f) => `      <file href="${escapeXml(f)}"/>`).join('\n');
}

/** imsmanifest.xml for SCORM 1.2. */
export function scorm12Manifest(course: Course, files: readonly string[]): string {
  const mastery = course.passingScore === null ? '' : `\n        <adlcp:masteryscore>${Math.round(course.passingScore * 100)}</adlcp:masteryscore>`;
  const title = escapeXml(course.title);
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${xmlId('manifest', course.id)}" version="1.0"
    xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
    xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
    xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
    xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="${xmlId('org', course.id)}">
    <organization identifier="${xmlId('org', course.id)}">
      <title>${title}</title>
      <item identifier="${xmlId('item', course.id)}" identifierref="${xmlId('sco', course.id)}" isvisible="true">
        <title>${title}</title>${mastery}
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="${xmlId('sco', course.id)}" type="webcontent" adlcp:scormtype="sco" href="${LAUNCH_PAGE}">
${fileList(files)}
    </resource>
  </resources>
</manifest>
`;
}

/** imsmanifest.xml for SCORM 2004 4th edition. */
export function scorm2004Manifest(course: Course, files: readonly string[]): string {
  const title = escapeXml(course.title);
  const sequencing = course.passingScore === null ? '' : `
        <imsss:sequencing>
          <imsss:objectives>
            <imsss:primaryObjective objectiveID="${xmlId('objective', course.id)}" satisfiedByMeasure="true">
              <imsss:minNormalizedMeasure>${course.passingScore}</imsss:minNormalizedMeasure>
            </imsss:primaryObjective>
          </imsss:objectives>
        </imsss:sequencing>`;
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${xmlId('manifest', course.id)}" version="1"
    xmlns="http://www.imsglobal.org/xsd/imscp_v1p1"
    xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_v1p3"
    xmlns:adlseq="http://www.adlnet.org/xsd/adlseq_v1p3"
    xmlns:adlnav="http://www.adlnet.org/xsd/adlnav_v1p3"
    xmlns:imsss="http://www.imsglobal.org/xsd/imsss"
    xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
    xsi:schemaLocation="http://www.imsglobal.org/xsd/imscp_v1p1 imscp_v1p1.xsd http://www.adlnet.org/xsd/adlcp_v1p3 adlcp_v1p3.xsd http://www.adlnet.org/xsd/adlseq_v1p3 adlseq_v1p3.xsd http://www.adlnet.org/xsd/adlnav_v1p3 adlnav_v1p3.xsd http://www.imsglobal.org/xsd/imsss imsss_v1p0.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>2004 4th Edition</schemaversion>
  </metadata>
  <organizations default="${xmlId('org', course.id)}">
    <organization identifier="${xmlId('org', course.id)}">
      <title>${title}</title>
      <item identifier="${xmlId('item', course.id)}" identifierref="${xmlId('sco', course.id)}">
        <title>${title}</title>${sequencing}
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="${xmlId('sco', course.id)}" type="webcontent" adlcp:scormType="sco" href="${LAUNCH_PAGE}">
${fileList(files)}
    </resource>
  </resources>
</manifest>
`;
}

/** The publisher's IRI of a course (cmi5's course id; its AU is this + "/au"). */
function courseIri(course: Course): string {
  return `urn:x-vector-geometry-lab:course:${course.id}`;
}

/** cmi5.xml: one course, one AU (moveOn CompletedAndPassed with a passing score, else Completed). */
export function cmi5CourseStructure(course: Course): string {
  const title = escapeXml(course.title);
  const description = escapeXml(course.description || course.title);
  const mastery = course.passingScore === null ? '' : ` masteryScore="${course.passingScore}"`;
  const moveOn = course.passingScore === null ? 'Completed' : 'CompletedAndPassed';
  const iri = escapeXml(courseIri(course));
  return `<?xml version="1.0" encoding="UTF-8"?>
<courseStructure xmlns="https://w3id.org/xapi/profiles/cmi5/v1/CourseStructure.xsd">
  <course id="${iri}">
    <title><langstring lang="en-US">${title}</langstring></title>
    <description><langstring lang="en-US">${description}</langstring></description>
  </course>
  <au id="${iri}/au" moveOn="${moveOn}"${mastery} launchMethod="AnyWindow">
    <title><langstring lang="en-US">${title}</langstring></title>
    <description><langstring lang="en-US">${description}</langstring></description>
    <url>${LAUNCH_PAGE}</url>
  </au>
</courseStructure>
`;
}
