/**
 * The one name Construct mode goes by in a lab: the id of the demo a construction is shown as,
 * of its companion panel and of its session among the lab's parts. A module of its own, so that
 * the surfaces can find the session without loading Construct mode.
 */
export const CONSTRUCT_DEMO_ID = 'construct';
