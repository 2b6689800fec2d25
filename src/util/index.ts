/**
 * The room util. Small building blocks with no subject of their own (a bounded cache, a DOM builder). May import:
 * nothing.
 */
export {};
