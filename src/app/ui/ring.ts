/**
 * A bounded ring of fixed-size records of float64s, oldest first. Storage grows by doubling up to the
 * capacity (so a short run costs little), then the oldest record is overwritten: never unbounded.
 */
export class Float64Ring {
  /** Floats per record. */
  readonly stride: number;
  /** Most records kept. */
  readonly capacity: number;
  private buffer: Float64Array;
  private start = 0;
  private count = 0;

  /**
   * @param stride floats per record (at least 1)
   * @param capacity records kept (at least 1)
   * @param initialRecords records allocated at first (grown by doubling up to `capacity`)
   */
  constructor(stride: number, capacity: number, initialRecords = 256) {
    this.stride = Math.max(1, Math.floor(stride));
    this.capacity = Math.max(1, Math.floor(capacity));
    this.buffer = new Float64Array(this.stride * Math.min(this.capacity, Math.max(1, initialRecords)));
  }

  /** Records held. */
  get length(): number {
    return this.count;
  }

  /** The backing array: read record `i` at `offsetOf(i)`. */
  get data(): Float64Array {
    return this.buffer;
  }

  /** Records the backing array has room for now (grows up to `capacity`). */
  get allocatedRecords(): number {
    return this.buffer.length / this.stride;
  }

  /** Offset in `data` of record `i` (0 = oldest). */
  offsetOf(i: number): number {
    return ((this.start + i) % this.allocatedRecords) * this.stride;
  }

  /**
   * Makes room for one record at the newest end (dropping the oldest when full) and returns its offset
   * in `data`; the caller writes `stride` floats there. The record's previous contents are stale.
   * Read `data` after calling this (growing replaces the array): `const o = r.push(); r.data[o] = …`.
   */
  push(): number {
    let slots = this.allocatedRecords;
    if (this.count === slots && slots < this.capacity) {
      // Still growing: no wrap has happened (start is 0), so the records are in order.
      const grown = new Float64Array(this.stride * Math.min(this.capacity, slots * 2));
      grown.set(this.buffer);
      this.buffer = grown;
      slots = this.allocatedRecords;
    }
    if (this.count < slots) {
      const offset = ((this.start + this.count) % slots) * this.stride;
      this.count++;
      return offset;
    }
    const offset = this.start * this.stride;
    this.start = (this.start + 1) % slots;
    return offset;
  }

  /** Forgets every record (keeps the storage). */
  clear(): void {
    this.start = 0;
    this.count = 0;
  }
}
