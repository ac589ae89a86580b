import { describe, expect, it } from 'vitest';
import { CommandHistory } from '../../../src/app/ui/history.ts';

describe('CommandHistory', () => {
  it('walks back with up and forward with down, then returns to the draft', () => {
    const h = new CommandHistory();
    h.push('takeoff');
    h.push('up 100');
    h.push('cw 90');
    expect(h.up('lan')).toBe('cw 90');
    expect(h.up('cw 90')).toBe('up 100');
    expect(h.up('up 100')).toBe('takeoff');
    expect(h.up('takeoff')).toBe('takeoff'); // stays at the oldest
    expect(h.down('takeoff')).toBe('up 100');
    expect(h.down('up 100')).toBe('cw 90');
    expect(h.down('cw 90')).toBe('lan'); // the draft typed before browsing
    expect(h.down('lan')).toBe('lan');
  });

  it('skips blanks and repeats, trims, and is bounded', () => {
    const h = new CommandHistory(3);
    for (const line of ['a', ' a ', '', '  ', 'b', 'c', 'd']) h.push(line);
    expect(h.items).toEqual(['b', 'c', 'd']);
  });

  it('does nothing on up with no history, and a push ends browsing', () => {
    const h = new CommandHistory();
    expect(h.up('x')).toBe('x');
    h.push('one');
    h.push('two');
    h.up('');
    h.push('three');
    expect(h.up('')).toBe('three');
  });
});
