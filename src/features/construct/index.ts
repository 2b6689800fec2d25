/**
 * Construct mode's pure parts, for the shell to wire: the picture of a construction
 * (drawables), its drag handles and sliders (handles), a construction as a demo declaration
 * (construction-demo), the tool bar and its sessions (tools), the object list (object-list),
 * share links (link-codec) and undo / redo (history). Pure TypeScript over src/construct and
 * src/core: no three.js, no DOM (only the types of the scene's drawables and the demos'
 * declarations), so all of it runs in Node.
 * May import: what src/features may import.
 */
export { constructionDrawables, drawableKey, objectIdOfKey, type ConstructDrawable } from './drawables';
export { handleParts, handleValues, handlesOf, sliderOf, slidersOf, valueFromHandles, type Handle, type HandlePart, type HandleRole, type Slider } from './handles';
export {
  constructionDemo, constructionFromState, constructionState, readoutOf, type ConstructionDemoOptions, type ConstructionRun, type RefusedValue,
} from './construction-demo';
export {
  cancel, finish, pick, promptOf, start, toolById, toolGroups, type PickTarget, type Picked, type SlotKind, type Tool, type ToolGroup, type ToolGroupId,
  type ToolSession, type ToolSlot, type ToolStep,
} from './tools';
export { deletePlan, objectRows, type DeletePlan, type ObjectRow } from './object-list';
export { LINK_VERSION, MAX_LINK_JSON, MAX_LINK_TEXT, decodeConstruction, encodeConstruction } from './link-codec';
export {
  canRedo, canUndo, commit, createHistory, redo, redoLabel, seal, undo, undoLabel, type CommitOptions, type History, type HistoryEntry,
} from './history';
export { isPaletteName, objectColor, objectLabel, pointText, roleColor, valueText, vectorText, type ObjectColor } from './style';
