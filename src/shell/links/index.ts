/**
 * The room shell/links. Links and files: the hash (hash.ts), reading links (parse-link.ts) and
 * writing them (format-link.ts), the lab page's address bar (address-bar.ts), state files and the
 * PNG (files.ts, lab-files.ts), and the Share & export section (share-panel.ts). May import:
 * src/core, src/scene's world options, src/demos, and the rest of src/shell.
 */
export {};
