/**
 * The one name Construct mode goes by in a lab: the id of the demo a construction is shown as,
 * of its companion panel and of its session among the lab's parts — the id construction tasks
 * report as their demo (src/tasks). A module of its own, so that the surfaces can find the
 * session without loading Construct mode.
 */
export { CONSTRUCT_TASK_DEMO as CONSTRUCT_DEMO_ID } from '../../../tasks/construct/task';
