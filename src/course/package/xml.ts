/** Text and attribute values for the XML files of a package (imsmanifest.xml, cmi5.xml). */

/**
 * `text` escaped for XML element content and attribute values: & < > " ' as entities. Characters
 * XML 1.0 cannot carry at all (control characters, lone surrogates) are dropped; the course
 * parser refuses them in titles already, so this only guards other callers.
 */
export function escapeXml(text: string): string {
  return text
    .replace(/[\u0000-\u0008\u000B\u000C\u000E-\u001F\uFFFE\uFFFF]|[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?<![\uD800-\uDBFF])[\uDC00-\uDFFF]/g, '')
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;')
    .replace(/'/g, '&apos;');
}

/** An XML NCName (an xs:ID) made from a course id: letters, digits, ".", "_", "-", starting with a letter. */
export function xmlId(prefix: string, id: string): string {
  return `${prefix}-${id.replace(/[^A-Za-z0-9._-]/g, '_')}`;
}
