/**
 * The room shell/lab. The lab engine: the Lab (lab.ts, a headless editor of one demo's state that
 * its parts subscribe to), its types (lab-types.ts: LabCore, LabOptions, LabFeatures), its parts
 * and the one way they load late (parts.ts), the one snapshot per update (snapshot.ts), the
 * actions (actions.ts), navigation (navigation.ts), the validated edits (lab-edits.ts), the task
 * seam (lab-tasks.ts), the demo list (demo-list.ts, catalogue.ts) and where optional code comes
 * from (module-source.ts: the first-frame budget). May import: src/util, src/core, src/scene,
 * src/demos, src/tasks, and the rest of src/shell.
 */
export {};
