/**
 * The cascade (src/core/control/cascade.ts) hands one loop's output to the next in place: the angle
 * loops write their rates (`RATE_ROLL…RATE_YAW`) where the rate loop reads its desired rates
 * (`RL_ROLL…`), and the rate loop its offsets (`OFFSET_ROLL…OFFSET_YAW`) where the mixer reads them
 * (`MIX_ROLL…`). That holds only while the layouts line up axis by axis; a reordered constant in one
 * file would mix up axes without any error, so it fails here.
 */
import { describe, expect, it } from 'vitest';
import { RATE_PITCH, RATE_ROLL, RATE_YAW } from '../../../src/core/control/attitudeControl.ts';
import { MIX_PITCH, MIX_ROLL, MIX_YAW } from '../../../src/core/control/mixer.ts';
import {
  OFFSET_PITCH,
  OFFSET_ROLL,
  OFFSET_YAW,
  RL_PITCH,
  RL_ROLL,
  RL_YAW,
} from '../../../src/core/control/rateControl.ts';

describe("the cascade's in-place hand-overs", () => {
  it('the angle loops write their rates where the rate loop reads them, axis by axis', () => {
    expect([RL_ROLL + RATE_ROLL, RL_ROLL + RATE_PITCH, RL_ROLL + RATE_YAW]).toEqual([
      RL_ROLL,
      RL_PITCH,
      RL_YAW,
    ]);
  });

  it('the rate loop writes its offsets where the mixer reads them, axis by axis', () => {
    expect([MIX_ROLL + OFFSET_ROLL, MIX_ROLL + OFFSET_PITCH, MIX_ROLL + OFFSET_YAW]).toEqual([
      MIX_ROLL,
      MIX_PITCH,
      MIX_YAW,
    ]);
  });
});
