/**
 * The room surfaces/embed. embed.html: its entry (embed.ts), postMessage with the parent page
 * (messages.ts) and the content height it reports (frame-size.ts). May import: what src/surfaces
 * may import.
 */
export {};
