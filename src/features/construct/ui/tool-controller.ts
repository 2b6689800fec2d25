/**
 * The tool in use, over the pure tool sessions (tools.ts): a tool is started from the tool bar,
 * filled by picks — a click on an object or on the ground (scene-pointer.ts), a row's Pick
 * button or a typed place (the keyboard) — and its last pick adds the new objects to the
 * construction (one history entry). As in GeoGebra the tool stays selected for the next object
 * until it is cancelled (Escape, its button again). What it waits for is said in words; a pick
 * of the wrong type is refused with a message and changes nothing.
 */
import { accepts, type ObjectType } from '../../../construct';
import type { Vec3 } from '../../../core/types';
import type { Drawable } from '../../../scene/drawables';
import type { LabCore } from '../../../shell/lab/lab-types';
import { cancel, finish, pick, promptOf, start, toolById, type PickTarget, type Tool, type ToolSession, type ToolSlot, type ToolStep } from '../tools';
import type { ConstructSession } from './session';

/** What the tool bar says when no tool is in use. */
export const IDLE_PROMPT = 'Pick a tool to add an object; drag the free objects to move them.';

/** The slot a session fills next (the last one repeats for a polygon). */
export function nextSlot(s: ToolSession): ToolSlot | undefined {
  const t = s.tool;
  return t.variadic ? t.slots[Math.min(s.picks.length, t.slots.length - 1)] : t.slots[s.picks.length];
}

/** Whether the next slot of `s` takes an object of `type`: true, or why not. */
export function slotTakes(s: ToolSession, type: ObjectType): true | string {
  const slot = nextSlot(s);
  if (!slot) return 'the tool has all it needs';
  const ok = slot.takes.kind === 'arg' ? accepts(slot.takes.type, type) : type === 'point';
  return ok ? true : `${slot.name} must be ${slot.words}, not a ${type}`;
}

export class ToolController {
  private current: ToolSession | null = null;
  /** The last thing the tool said (a refusal, what it added), shown under the prompt. */
  message = '';
  private generation = -1;
  private readonly listeners = new Set<() => void>();

  constructor(private readonly lab: LabCore, private readonly session: ConstructSession) {}

  /** The tool session in use, or null. */
  get active(): ToolSession | null {
    if (this.generation !== this.session.generation) {
      // A new construction was opened: the tool in use was for the last one.
      this.generation = this.session.generation;
      this.current = null;
      this.message = '';
    }
    return this.current;
  }

  get tool(): Tool | null {
    return this.active?.tool ?? null;
  }

  /** What the tool waits for, in words. */
  get prompt(): string {
    const s = this.active;
    return s ? promptOf(s) : IDLE_PROMPT;
  }

  /** Whether the next slot takes a place typed or clicked (a point tool, a vector's tip, a new point for an argument). */
  get takesPlace(): boolean {
    const slot = this.active && nextSlot(this.active);
    return !!slot && slot.ground;
  }

  /** Whether the next slot takes a number (a new scalar). */
  get takesNumber(): boolean {
    const slot = this.active && nextSlot(this.active);
    return !!slot && slot.takes.kind === 'arg' && slot.takes.type === 'scalar';
  }

  /** Whether Finish can complete the tool now (a polygon with enough vertices). */
  get canFinish(): boolean {
    const s = this.active;
    return !!s?.tool.variadic && s.picks.length >= s.tool.variadic.min;
  }

  onChange(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => void this.listeners.delete(fn);
  }

  /** Starts the tool `id` (its button again: ends it). */
  use(id: string): void {
    if (this.active?.tool.id === id) {
      this.cancel();
      return;
    }
    const t = toolById(id);
    if (!t) return;
    this.message = '';
    this.current = null;
    this.follow(start(this.session.construction, t));
  }

  /** Fills the next slot: an object's id, a place, or a number. */
  pick(target: PickTarget): void {
    const s = this.active;
    if (!s) return;
    this.follow(pick(this.session.construction, s, target));
  }

  finish(): void {
    const s = this.active;
    if (s) this.follow(finish(this.session.construction, s));
  }

  /** A click that picked nothing: says so, and what the tool waits for. */
  miss(why: string): void {
    const s = this.active;
    if (!s) return;
    this.message = `${s.tool.label}: ${why}. ${promptOf(s).replace(/^[^:]*: /, '')}`.replace(/\. (\w)/, (_, c: string) => `. ${c.toUpperCase()}`);
    this.lab.live.announce(this.message);
    for (const fn of [...this.listeners]) fn();
  }

  /** Ends the tool in use (Escape): nothing is added. */
  cancel(): void {
    const s = this.active;
    if (!s) return;
    this.follow(cancel(s));
  }

  /** The objects the tool will add (new points picked on the ground), drawn until it completes. */
  pendingDrawables(): Drawable[] {
    const s = this.active;
    if (!s) return [];
    return s.pending.filter((o) => o.type === 'point').map((o) => ({
      kind: 'point', key: `construct-tool:${String(o.id)}`, at: o.value as Vec3, color: 'helper', label: String(o.id),
    }));
  }

  /** The ids picked so far (objects of the construction or new ones). */
  picked(): readonly string[] {
    return (this.active?.picks ?? []).flatMap((p) => ('id' in p ? [p.id] : []));
  }

  private follow(step: ToolStep): void {
    switch (step.kind) {
      case 'waiting':
        this.current = step.session;
        break;
      case 'refused':
        this.current = step.session;
        this.message = step.message;
        this.lab.live.announce(step.message);
        break;
      case 'complete': {
        const tool = this.current?.tool ?? null;
        this.message = step.message.replace(/^added/, 'Added');
        this.session.apply(step.construction, step.message);
        this.lab.live.announce(this.message);
        // The tool stays selected for the next object, as in GeoGebra.
        this.current = null;
        if (tool && tool.slots.length > 0) {
          const again = start(this.session.construction, tool);
          if (again.kind === 'waiting') this.current = again.session;
        }
        break;
      }
      case 'cancelled':
        this.current = null;
        this.message = step.message.charAt(0).toUpperCase() + step.message.slice(1);
        this.lab.live.announce(this.message);
        break;
    }
    for (const fn of [...this.listeners]) fn();
  }
}
