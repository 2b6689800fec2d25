/**
 * The room surfaces/page. The lab page (index.html): its entry (main.ts), the automation API
 * `window.vectorLab` (api.ts), and Share & export's actions (share-actions.ts). May import: what
 * src/surfaces may import.
 */
export {};
