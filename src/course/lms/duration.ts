/** Durations as ISO 8601 text: SCORM 2004's timeinterval and cmi5's result.duration. */

/** `seconds` as an ISO 8601 duration, to the hundredth: PT1H2M3.5S. */
export function isoDuration(seconds: number): string {
  const s = Math.max(0, Math.round(seconds * 100) / 100);
  const h = Math.floor(s / 3600);
  const m = Math.floor(s / 60) % 60;
  const rest = Math.round((s - h * 3600 - m * 60) * 100) / 100;
  return `PT${h ? `${h}H` : ''}${m ? `${m}M` : ''}${rest}S`;
}
