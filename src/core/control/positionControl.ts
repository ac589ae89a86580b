/**
 * Position → velocity, the outer loop of the paper's cascade (§3.3.5, eq. 22 horizontal, eq. 24
 * vertical): a proportional demand toward the target plus the move profile's velocity feed-forward,
 * saturated to the commanded speed and v_h,max horizontally and to ±v_max vertically. In sticks mode
 * (`rc`) a deflected stick gives the velocity directly (in the heading frame) and a centred one holds
 * the position it had when centred. World ENU, m and m/s.
 */
import { clamp } from '../math/angles.ts';
import { hypot2 } from '../math/hypot.ts';
import type { ControllerSetpoint } from './controller.ts';

/**
 * Where `desiredVelocityFrom` reads its numbers in `args`: the gains (1/s), the airframe's speed
 * limits (m/s) and the unwrapped heading (rad).
 */
export const DV_KP_HORIZONTAL = 0;
export const DV_KP_VERTICAL = 1;
export const DV_MAX_HORIZONTAL = 2;
export const DV_MAX_VERTICAL = 3;
export const DV_HEADING = 4;
export const DV_ARGS = 5;

/**
 * Writes the desired velocity (world ENU, m/s) into `out[o … o + 2]` for the drone at `positionWorldM`,
 * with the gains, speed limits and unwrapped heading (sticks are turned with it) at `args[a + DV_…]`.
 */
export function desiredVelocityFrom(
  args: Float64Array,
  a: number,
  sp: ControllerSetpoint,
  positionWorldM: ArrayLike<number>,
  out: Float64Array,
  o: number,
): void {
  const horizontalPerS = args[a + DV_KP_HORIZONTAL] ?? 0;
  const verticalPerS = args[a + DV_KP_VERTICAL] ?? 0;
  const headingRad = args[a + DV_HEADING] ?? 0;
  const x = positionWorldM[0] ?? 0;
  const y = positionWorldM[1] ?? 0;
  const z = positionWorldM[2] ?? 0;
  const target = sp.positionWorldM;
  let vdx: number;
  let vdy: number;
  let vdz: number;
  if (sp.mode === 'position') {
    const ff = sp.velocityFeedForwardWorldMps;
    vdx = horizontalPerS * ((target[0] ?? 0) - x) + (ff[0] ?? 0);
    vdy = horizontalPerS * ((target[1] ?? 0) - y) + (ff[1] ?? 0);
    vdz = sp.descentRateMps > 0 ? -sp.descentRateMps : verticalPerS * ((target[2] ?? 0) - z) + (ff[2] ?? 0); // paper eq. 24
  } else {
    const stick = sp.stickVelocityHeadingMps;
    const forward = stick[0] ?? 0;
    const left = stick[1] ?? 0;
    const up = stick[2] ?? 0;
    if (forward === 0 && left === 0) {
      vdx = horizontalPerS * ((target[0] ?? 0) - x);
      vdy = horizontalPerS * ((target[1] ?? 0) - y);
    } else {
      vdx = Math.cos(headingRad) * forward - Math.sin(headingRad) * left;
      vdy = Math.sin(headingRad) * forward + Math.cos(headingRad) * left;
    }
    vdz = up !== 0 ? up : verticalPerS * ((target[2] ?? 0) - z);
  }
  const limit = Math.min(sp.speedLimitMps, args[a + DV_MAX_HORIZONTAL] ?? 0);
  const speed = hypot2(vdx, vdy);
  if (speed > limit) {
    vdx *= limit / speed;
    vdy *= limit / speed;
  }
  out[o] = vdx;
  out[o + 1] = vdy;
  const maxVertical = args[a + DV_MAX_VERTICAL] ?? 0;
  out[o + 2] = clamp(vdz, -maxVertical, maxVertical);
}
