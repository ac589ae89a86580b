/**
 * The simulation worker's message queue (src/worker/heldMessages.ts): messages are handled in arrival
 * order; a hold (controller modules loading) or a message that must wait (a big scene while the shard
 * workers start) keeps it and every later one back, in order, until the hold ends.
 */
import { describe, expect, it } from 'vitest';
import { HeldMessages } from '../../src/worker/heldMessages.ts';

/** A queue over strings: `big…` messages wait while `starting.value`; `ctl` holds until unheld. */
function queue(starting: { value: boolean }) {
  const handled: string[] = [];
  const messages: HeldMessages<string> = new HeldMessages(
    (m) => {
      handled.push(m);
      if (m === 'ctl') messages.hold('controllers');
    },
    (m) => (starting.value && m.startsWith('big') ? 'threads' : undefined),
  );
  return { handled, messages };
}

describe('HeldMessages', () => {
  it('handles messages at once, in order, while nothing holds them', () => {
    const { handled, messages } = queue({ value: false });
    for (const m of ['a', 'big', 'b']) messages.push(m);
    expect(handled).toEqual(['a', 'big', 'b']);
    expect(messages.waiting).toBe(0);
  });

  it('keeps a message that must wait, and all after it, until its hold ends', () => {
    const starting = { value: true };
    const { handled, messages } = queue(starting);
    for (const m of ['small', 'big', 'step', 'small2']) messages.push(m);
    expect(handled).toEqual(['small']);
    expect(messages.waiting).toBe(3);
    starting.value = false;
    messages.unhold('threads');
    expect(handled).toEqual(['small', 'big', 'step', 'small2']);
    expect(messages.waiting).toBe(0);
  });

  it('keeps every message after one that holds, until both holds are over', () => {
    const starting = { value: true };
    const { handled, messages } = queue(starting);
    for (const m of ['ctl', 'big', 'x']) messages.push(m);
    expect(handled).toEqual(['ctl']);
    // The threads settle first: the controllers' hold still keeps the rest back.
    starting.value = false;
    messages.unhold('threads');
    expect(handled).toEqual(['ctl']);
    messages.unhold('controllers');
    expect(handled).toEqual(['ctl', 'big', 'x']);
  });

  it('a message that must wait behind a held one takes its hold when its turn comes', () => {
    const starting = { value: true };
    const { handled, messages } = queue(starting);
    for (const m of ['ctl', 'big', 'x']) messages.push(m);
    messages.unhold('controllers');
    expect(handled).toEqual(['ctl']);
    expect(messages.waiting).toBe(2);
    starting.value = false;
    messages.unhold('threads');
    expect(handled).toEqual(['ctl', 'big', 'x']);
  });

  it('ending a hold that is not held changes nothing', () => {
    const { handled, messages } = queue({ value: true });
    messages.push('big');
    messages.unhold('controllers');
    expect(handled).toEqual([]);
    expect(messages.waiting).toBe(1);
  });
});
