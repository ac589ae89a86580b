/**
 * The simulation worker's incoming messages, handled in arrival order, except while something holds
 * them: controller modules loading (the scene after a `controllers` message may use their kinds), or
 * the shard workers starting when the next message loads a scene they are to run. A held message
 * and every one after it wait; nothing is reordered or dropped.
 */
export class HeldMessages<M> {
  private readonly queue: M[] = [];
  private readonly holds = new Set<string>();

  /**
   * `handle` takes each message in turn; `mustWait` names what the next message has to wait for
   * (a hold it then takes, until `unhold`), or undefined to handle it now.
   */
  constructor(
    private readonly handle: (message: M) => void,
    private readonly mustWait: (message: M) => string | undefined,
  ) {}

  /** Messages waiting. */
  get waiting(): number {
    return this.queue.length;
  }

  /** Takes `message`: handled now unless something holds the queue or it must wait. */
  push(message: M): void {
    this.queue.push(message);
    this.release();
  }

  /** Holds every message from the next one on until `unhold(reason)`. */
  hold(reason: string): void {
    this.holds.add(reason);
  }

  /** Ends the hold `reason` (nothing when it was not held) and handles what then may go. */
  unhold(reason: string): void {
    if (this.holds.delete(reason)) this.release();
  }

  private release(): void {
    while (this.holds.size === 0 && this.queue.length > 0) {
      const next = this.queue[0] as M;
      const reason = this.mustWait(next);
      if (reason !== undefined) {
        this.holds.add(reason);
        return;
      }
      this.queue.shift();
      this.handle(next);
    }
  }
}
