/**
 * The room shell/panel. The demo panel and its sections (panels.ts, panel-section.ts): the formula
 * with live numbers (formula-panel.ts, formula-rows.ts, tex-patch.ts, formula-fit.ts), the values
 * table, the fields (gui-panel.ts, lil-gui), and which sections are on screen during a drag
 * (on-screen.ts). May import: src/util, src/core, src/demos, and the rest of src/shell.
 */
export {};
