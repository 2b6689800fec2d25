/**
 * The room shell. The lab engine and its parts: shell/lab (the Lab: a headless editor of one
 * demo's state, its parts, the one snapshot per update, the actions, navigation, the task seam),
 * shell/state (the state, its validation and history), shell/stage (the scene view, handles,
 * toolbar, camera keys, activation), shell/panel (the panel's sections: formula, values, fields),
 * shell/links (the address bar, links, state files, share & export) and shell/dom (DOM helpers,
 * the page's structure, the home page, styles.css). It imports none of the optional features nor
 * the surfaces: it loads them through the features it is given (LabFeatures). May import:
 * src/util, src/core, src/scene, src/demos, src/tasks (the task checker's demo lookup).
 */
export {};
