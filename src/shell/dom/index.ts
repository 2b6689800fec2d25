/**
 * The room shell/dom. DOM helpers (el, frames, idle time), the live region and the notice, the
 * lab's page structure (lab-page.ts), the home page's cards (picker.ts) and the shell's
 * stylesheet. May import: src/demos' types; nothing else of the shell.
 */
export {};
