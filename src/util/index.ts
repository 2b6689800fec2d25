/**
 * The room util. Small building blocks with no subject of their own (a bounded cache). May import:
 * nothing.
 */
export {};
