/**
 * Synchronised motion of a formation's members (the virtual-structure / CAPT way): every member follows
 * its own path p_i(s) with one shared progress s(t) ∈ [0, 1], so all start and arrive together. With
 * the optimal slot assignment and straight paths this keeps members apart (Turpin et al., CAPT, 2014);
 * for moves of the whole formation the paths are the slots of a rigid body, so spacing never changes.
 *
 * The timing law is a smoothstep s(τ) = 3τ² − 2τ³, τ = t/T, with T chosen so that the longest path
 * never exceeds the formation speed (peak 1.5·L/T) nor 1 m/s² (peak 6·L/T²). Each control period every
 * member's setpoint gets its point on the path and the path's velocity as a feed-forward.
 */
import { wrapPi } from '../math/angles.ts';
import type { Drone } from '../sim/drone.ts';
import { hypot2 } from '../math/hypot.ts';

/** Writes member `index`'s point at progress `s` into `out` (world ENU, m). */
export type MemberPath = (index: number, s: number, out: Float64Array) => void;

const MAX_ACCELERATION_MPS2 = 1;
/** Progress step of the finite-difference feed-forward velocity. */
const FD_STEP = 1e-4;

/**
 * One synchronised motion of a formation's members (see the module comment): `drive` writes every
 * member's setpoint (world ENU, m; feed-forward velocity m/s; yaw rad) for the time given.
 */
export class SynchronisedMotion {
  readonly durationS: number;
  private readonly point = new Float64Array(3);
  private readonly ahead = new Float64Array(3);
  /** Each member's target yaw at s = 0, unwrapped in its own controller's terms, rad. */
  private readonly baseYawRad: Float64Array;
  private readonly startHeadingRad: number;

  /**
   * @param members the drones, in the order `path` indexes them
   * @param path each member's path over s ∈ [0, 1]
   * @param longestPathM length of the longest member path, m
   * @param speedMps the formation's speed limit, m/s
   * @param headingAt the formation heading at progress s (unwrapped: a turn of 3π/2 stays one), rad
   * @param startS simulated time the motion starts, s
   */
  constructor(
    private readonly members: readonly Drone[],
    private readonly path: MemberPath,
    longestPathM: number,
    speedMps: number,
    private readonly headingAt: (s: number) => number,
    private readonly startS: number,
  ) {
    const length = Math.max(longestPathM, 1e-6);
    this.startHeadingRad = headingAt(0);
    // Every member faces the formation heading, by its own short way round.
    this.baseYawRad = new Float64Array(members.length);
    members.forEach((drone, i) => {
      const yaw = drone.headingUnwrappedRad;
      this.baseYawRad[i] = yaw + wrapPi(this.startHeadingRad - yaw);
    });
    this.durationS = Math.max(
      (1.5 * length) / speedMps,
      Math.sqrt((6 * length) / MAX_ACCELERATION_MPS2),
      0.1,
    );
  }

  /** Progress at simulated time `timeS`. */
  progress(timeS: number): number {
    const tau = Math.min(1, Math.max(0, (timeS - this.startS) / this.durationS));
    return tau * tau * (3 - 2 * tau);
  }

  /** ds/dt at `timeS`, 1/s. */
  private progressRate(timeS: number): number {
    const tau = (timeS - this.startS) / this.durationS;
    if (tau <= 0 || tau >= 1) return 0;
    return (6 * tau * (1 - tau)) / this.durationS;
  }

  /** Writes every member's setpoint for `timeS`; returns true once the progress has reached 1. */
  drive(timeS: number): boolean {
    const s = this.progress(timeS);
    const rate = this.progressRate(timeS);
    const turn = this.headingAt(s) - this.startHeadingRad;
    for (let i = 0; i < this.members.length; i++) {
      const drone = this.members[i];
      if (drone === undefined || drone.phase !== 'flying') continue;
      this.path(i, s, this.point);
      this.path(i, Math.min(1, s + FD_STEP), this.ahead);
      const sp = drone.setpoint;
      sp.mode = 'position';
      sp.descentRateMps = 0;
      sp.targetX = this.point[0] ?? 0;
      sp.targetY = this.point[1] ?? 0;
      sp.targetZ = this.point[2] ?? 0;
      const scale = s + FD_STEP <= 1 ? rate / FD_STEP : 0;
      sp.feedForwardVelocityX = ((this.ahead[0] ?? 0) - sp.targetX) * scale;
      sp.feedForwardVelocityY = ((this.ahead[1] ?? 0) - sp.targetY) * scale;
      sp.feedForwardVelocityZ = ((this.ahead[2] ?? 0) - sp.targetZ) * scale;
      // The feed-forward does the following; the loop only trims, so allow the path speed plus margin.
      sp.speedLimitMps = Math.max(
        drone.speedMps,
        hypot2(sp.feedForwardVelocityX, sp.feedForwardVelocityY) * 1.5 + 0.5,
      );
      sp.targetYawRad = (this.baseYawRad[i] ?? 0) + turn;
    }
    return s >= 1;
  }
}
