/**
 * The console's command history: ↑ walks back through earlier commands, ↓ forward and finally back
 * to what was being typed. Bounded (the oldest entries are dropped).
 */
export class CommandHistory {
  private readonly entries: string[] = [];
  /** Index into `entries` while browsing; `entries.length` = not browsing. */
  private cursor = 0;
  private draft = '';

  /** @param capacity most commands remembered */
  constructor(readonly capacity = 200) {}

  /** Commands remembered, oldest first. */
  get items(): readonly string[] {
    return this.entries;
  }

  /** Remembers a submitted command (blank lines and a repeat of the last one are not added). */
  push(text: string): void {
    const line = text.trim();
    if (line !== '' && this.entries[this.entries.length - 1] !== line) {
      this.entries.push(line);
      if (this.entries.length > this.capacity) this.entries.splice(0, this.entries.length - this.capacity);
    }
    this.cursor = this.entries.length;
    this.draft = '';
  }

  /** ↑: the previous command; `current` (the input's text) is kept as the draft when browsing starts. */
  up(current: string): string {
    if (this.cursor >= this.entries.length) {
      this.cursor = this.entries.length;
      this.draft = current;
    }
    if (this.cursor > 0) this.cursor--;
    return this.entries[this.cursor] ?? current;
  }

  /** ↓: the next command, or the draft after the newest. */
  down(current: string): string {
    if (this.cursor >= this.entries.length) return current;
    this.cursor++;
    return this.cursor >= this.entries.length ? this.draft : (this.entries[this.cursor] ?? this.draft);
  }
}
