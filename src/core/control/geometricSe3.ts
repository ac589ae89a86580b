/**
 * The geometric tracking controller on SE(3) of Lee, Leok & McClamroch ("Geometric tracking control of
 * a quadrotor UAV on SE(3)", CDC 2010; the controller RotorPy ships as `se3_control`), in our frames
 * (world ENU, z up; body FLU). With position and velocity errors e_p = p − p_d, e_v = v − v_d:
 *   F_d = m·(−k_p·e_p − k_v·e_v + g·e3 + a_d)                       (eq. 11, thrust vector, world)
 *   b3_d = F_d/‖F_d‖,  b2_d = b3_d × b1_c / ‖·‖,  b1_d = b2_d × b3_d,  b1_c = (cos ψ_d, sin ψ_d, 0)
 *   f = F_d · R·e3                                                   (eq. 11, collective thrust)
 *   e_R = ½·(R_dᵀR − RᵀR_d)^∨,  e_Ω = Ω − RᵀR_d·Ω_d,  Ω_d = (0, 0, ψ̇_d)
 *   M = J·(−k_R·e_R − k_Ω·e_Ω) + Ω × J·Ω                             (eq. 12, body torques)
 * About body z the gains are separate and softer: a quadrotor's yaw authority is a few per cent of
 * its tilt authority. The gains are per unit mass and inertia (natural frequencies squared and damping rates), so one set
 * suits airframes of any size. Two practical limits the paper leaves out: the position error's
 * velocity demand is capped at the commanded speed (so a paper-style step move flies at `speed`, as
 * the cascade does), and the tilt of F_d at 30°, the cascade's limit; and one addition, a bounded
 * integral of the position error (k_i), without which a steady wind leaves a steady offset. Its output is thrust and
 * torques; the shared allocation (allocation.ts) turns them into rotor speeds.
 *
 * The move profile's acceleration feed-forward a_d goes in with a lead, a_d + τ·da_d/dt: the tilt
 * loop (k_R, k_Ω) makes the thrust direction follow its demand as k_R/(s² + k_Ω·s + k_R), whose lag
 * at the profile's low frequencies is τ = k_Ω/k_R (0.13 s with the defaults), so without the lead the
 * drone brakes 0.13 s late and overshoots a Tello move by up to 6.9 cm at 1 m/s; with it, by at most
 * 1.0 cm (docs/control.md). The same compensation as the cascade's (its angle loop's τ = 1/K_P); zero
 * for the paper's step moves, which carry no feed-forward.
 */
import type { Controller, ControllerFactory, ControllerInput, ControllerOutput } from './controller.ts';
import { hypot2, hypot3 } from '../math/hypot.ts';

/** Gains of `geometric-se3`, with their units and defaults. */
export const GEOMETRIC_SE3_GAINS = {
  /** Position stiffness k_p, 1/s² (natural frequency² of the position loop). */
  positionPerS2: { default: 4, unit: '1/s²', min: 0, max: 400 },
  /** Velocity damping k_v, 1/s. */
  velocityPerS: { default: 3.2, unit: '1/s', min: 0, max: 100 },
  /** Integral of the position error k_i, 1/s³ (rejects steady wind; not in Lee et al. 2010). */
  integralPerS3: { default: 1.5, unit: '1/s³', min: 0, max: 100 },
  /** Roll and pitch stiffness k_R, 1/s². */
  attitudePerS2: { default: 120, unit: '1/s²', min: 0, max: 10000 },
  /** Roll and pitch rate damping k_Ω, 1/s. */
  ratePerS: { default: 16, unit: '1/s', min: 0, max: 500 },
  /** Yaw stiffness, 1/s² (softer: a quadrotor's yaw authority is small). */
  yawPerS2: { default: 16, unit: '1/s²', min: 0, max: 10000 },
  /** Yaw rate damping, 1/s. */
  yawRatePerS: { default: 8, unit: '1/s', min: 0, max: 500 },
  /** Largest tilt of the thrust vector, degrees. */
  maxTiltDeg: { default: 30, unit: '°', min: 1, max: 80 },
} as const;

export type GeometricSe3Gains = { readonly [K in keyof typeof GEOMETRIC_SE3_GAINS]: number };

/** Gravity when the scene gives none, m/s² (paper Table 2). */
const DEFAULT_GRAVITY_MPS2 = 9.8;
/** The integral grows only while the position error is within this, m (per axis). */
const INTEGRAL_BAND_M = 0.3;
/** Bound of each component of the position-error integral, m·s. */
const MAX_INTEGRAL_MS = 2;

/** Row-major rotation matrix of a unit quaternion (w, x, y, z): body FLU → world ENU. */
function rotationOf(q: ArrayLike<number>, out: Float64Array): void {
  const w = q[0] ?? 1;
  const x = q[1] ?? 0;
  const y = q[2] ?? 0;
  const z = q[3] ?? 0;
  out[0] = 1 - 2 * (y * y + z * z);
  out[1] = 2 * (x * y - w * z);
  out[2] = 2 * (x * z + w * y);
  out[3] = 2 * (x * y + w * z);
  out[4] = 1 - 2 * (x * x + z * z);
  out[5] = 2 * (y * z - w * x);
  out[6] = 2 * (x * z - w * y);
  out[7] = 2 * (y * z + w * x);
  out[8] = 1 - 2 * (x * x + y * y);
}

/** E = R_dᵀR into `out`, all row-major 3×3 (E_ij = Σ_k R_d,ki·R_kj). */
function errorMatrix(rd: Float64Array, r: Float64Array, out: Float64Array): void {
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++)
      out[3 * i + j] =
        (rd[i] ?? 0) * (r[j] ?? 0) + (rd[3 + i] ?? 0) * (r[3 + j] ?? 0) + (rd[6 + i] ?? 0) * (r[6 + j] ?? 0);
}

export class GeometricSe3Controller implements Controller {
  private readonly r = new Float64Array(9);
  private readonly rd = new Float64Array(9);
  /** ∫(p_d − p) dt, world ENU, m·s; bounded so a long saturation cannot wind it up. */
  private readonly integral = new Float64Array(3);
  /** The acceleration feed-forward of the last period, world ENU, m/s² (for its rate of change). */
  private readonly lastFeedForwardMps2 = new Float64Array(2);
  /** E = R_dᵀR of this period, row-major. */
  private readonly e = new Float64Array(9);
  /** tan of the largest tilt (a constant of the gains). */
  private readonly tanMaxTilt: number;
  /** The tilt loop's lag k_Ω/k_R, s (module comment). */
  private readonly lagS: number;

  constructor(
    private readonly gains: GeometricSe3Gains,
    private readonly massKg: number,
    private readonly inertiaKgM2: readonly [number, number, number],
    /** The scene's gravity, m/s². */
    private readonly gravityMps2 = DEFAULT_GRAVITY_MPS2,
  ) {
    this.tanMaxTilt = Math.tan((gains.maxTiltDeg * Math.PI) / 180);
    this.lagS = gains.attitudePerS2 > 0 ? gains.ratePerS / gains.attitudePerS2 : 0;
  }

  reset(): void {
    this.integral.fill(0);
    this.lastFeedForwardMps2.fill(0);
  }

  update(input: ControllerInput, out: ControllerOutput): void {
    const g = this.gains;
    const { state, setpoint: sp } = input;
    const m = this.massKg;
    const p = state.positionWorldM;
    const v = state.velocityWorldMps;
    const sticks = sp.mode === 'sticks';
    // Desired velocity: feed-forward plus the position error's demand, capped at the commanded speed.
    const kpOverKv = g.velocityPerS > 0 ? g.positionPerS2 / g.velocityPerS : 0;
    let vdx: number;
    let vdy: number;
    let vdz: number;
    const heading = state.headingUnwrappedRad;
    // The yaw to face: the target, at most 90° ahead so a long turn goes the commanded way (as the
    // cascade's yaw loop); while the yaw stick turns the drone, where it faces now.
    const turning = sticks && sp.yawRateRadPerS !== 0;
    const yawError = turning ? 0 : Math.max(-Math.PI / 2, Math.min(Math.PI / 2, sp.yawRad - heading));
    const yawDesired = heading + yawError;
    const stickF = sp.stickVelocityHeadingMps[0] ?? 0;
    const stickL = sp.stickVelocityHeadingMps[1] ?? 0;
    const stickU = sp.stickVelocityHeadingMps[2] ?? 0;
    if (sticks && (stickF !== 0 || stickL !== 0)) {
      vdx = Math.cos(heading) * stickF - Math.sin(heading) * stickL;
      vdy = Math.sin(heading) * stickF + Math.cos(heading) * stickL;
    } else {
      vdx = kpOverKv * ((sp.positionWorldM[0] ?? 0) - (p[0] ?? 0));
      vdy = kpOverKv * ((sp.positionWorldM[1] ?? 0) - (p[1] ?? 0));
      const limit = Math.min(sp.speedLimitMps, input.airframe.maxHorizontalSpeedMps);
      const demand = hypot2(vdx, vdy);
      if (demand > limit) {
        vdx *= limit / demand;
        vdy *= limit / demand;
      }
      if (!sticks) {
        vdx += sp.velocityFeedForwardWorldMps[0] ?? 0;
        vdy += sp.velocityFeedForwardWorldMps[1] ?? 0;
      }
    }
    if (sp.descentRateMps > 0) vdz = -sp.descentRateMps;
    else if (sticks && stickU !== 0) vdz = stickU;
    else {
      vdz = kpOverKv * ((sp.positionWorldM[2] ?? 0) - (p[2] ?? 0));
      if (!sticks) vdz += sp.velocityFeedForwardWorldMps[2] ?? 0;
    }
    const vMax = input.airframe.maxVerticalSpeedMps;
    vdz = vdz > vMax ? vMax : vdz < -vMax ? -vMax : vdz;
    // Integral of the position error, only while holding or tracking a position (not on sticks or
    // landing) and near it (integral separation: a move's large error must not wind it up).
    const holding = !sticks && sp.descentRateMps <= 0;
    const integral = this.integral;
    for (let k = 0; k < 3; k++) {
      const error = (sp.positionWorldM[k] ?? 0) - (p[k] ?? 0);
      const e = holding && Math.abs(error) < INTEGRAL_BAND_M ? error : 0;
      const next = (integral[k] ?? 0) + e * input.periodS;
      integral[k] =
        next > MAX_INTEGRAL_MS ? MAX_INTEGRAL_MS : next < -MAX_INTEGRAL_MS ? -MAX_INTEGRAL_MS : next;
    }
    const ki = g.integralPerS3;
    const accel = sp.accelerationFeedForwardWorldMps2;
    // The acceleration feed-forward with the tilt loop's lag led (module comment), m/s².
    const last = this.lastFeedForwardMps2;
    const lagS = this.lagS;
    const ffx = sticks ? 0 : (accel[0] ?? 0);
    const ffy = sticks ? 0 : (accel[1] ?? 0);
    const ledX = ffx + (lagS * (ffx - (last[0] ?? 0))) / input.periodS;
    const ledY = ffy + (lagS * (ffy - (last[1] ?? 0))) / input.periodS;
    last[0] = ffx;
    last[1] = ffy;
    const ax = ledX + ki * (integral[0] ?? 0);
    const ay = ledY + ki * (integral[1] ?? 0);
    // Vertically the thrust magnitude acts at once (no tilt to wait for): no lead.
    const az = (sticks ? 0 : (sp.accelerationFeedForwardWorldMps2[2] ?? 0)) + ki * (integral[2] ?? 0);
    // Thrust vector per unit mass (eq. 11): k_v·(v_d − v) = −k_p·e_p − k_v·e_v while the cap is off.
    let fx = g.velocityPerS * (vdx - (v[0] ?? 0)) + ax;
    let fy = g.velocityPerS * (vdy - (v[1] ?? 0)) + ay;
    const gravity = this.gravityMps2;
    const fz = Math.max(0.1 * gravity, g.velocityPerS * (vdz - (v[2] ?? 0)) + az + gravity);
    const horizontal = hypot2(fx, fy);
    const maxHorizontal = fz * this.tanMaxTilt;
    if (horizontal > maxHorizontal) {
      fx *= maxHorizontal / horizontal;
      fy *= maxHorizontal / horizontal;
    }
    const norm = hypot3(fx, fy, fz);
    // Desired frame: b3 along the thrust, b1 toward the heading.
    const b3x = fx / norm;
    const b3y = fy / norm;
    const b3z = fz / norm;
    const c1x = Math.cos(yawDesired);
    const c1y = Math.sin(yawDesired);
    let b2x = b3y * 0 - b3z * c1y;
    let b2y = b3z * c1x - b3x * 0;
    let b2z = b3x * c1y - b3y * c1x;
    const n2 = hypot3(b2x, b2y, b2z);
    b2x /= n2;
    b2y /= n2;
    b2z /= n2;
    const b1x = b2y * b3z - b2z * b3y;
    const b1y = b2z * b3x - b2x * b3z;
    const b1z = b2x * b3y - b2y * b3x;
    const rd = this.rd;
    rd[0] = b1x;
    rd[1] = b2x;
    rd[2] = b3x;
    rd[3] = b1y;
    rd[4] = b2y;
    rd[5] = b3y;
    rd[6] = b1z;
    rd[7] = b2z;
    rd[8] = b3z;
    const r = this.r;
    rotationOf(state.attitudeWxyz, r);
    // Collective thrust: the thrust vector projected on the body z axis (third column of R).
    out.collectiveThrustN = m * (fx * (r[2] ?? 0) + fy * (r[5] ?? 0) + fz * (r[8] ?? 0));
    // e_R = ½ (R_dᵀR − RᵀR_d)^∨: with E = R_dᵀR, e_R = ½ (E32 − E23, E13 − E31, E21 − E12).
    const e = this.e;
    errorMatrix(rd, r, e);
    const eRx = 0.5 * ((e[7] ?? 0) - (e[5] ?? 0));
    const eRy = 0.5 * ((e[2] ?? 0) - (e[6] ?? 0));
    const eRz = 0.5 * ((e[3] ?? 0) - (e[1] ?? 0));
    // Ω_d = (0, 0, ψ̇_d) in the desired frame, seen in the body frame: RᵀR_d·Ω_d = ψ̇_d · (Eᵀ)_{:,3}.
    const yawRate = turning ? sp.yawRateRadPerS : 0;
    const om = state.bodyRatesRadPerS;
    const wx = om[0] ?? 0;
    const wy = om[1] ?? 0;
    const wz = om[2] ?? 0;
    const eWx = wx - yawRate * (e[6] ?? 0);
    const eWy = wy - yawRate * (e[7] ?? 0);
    const eWz = wz - yawRate * (e[8] ?? 0);
    const jx = this.inertiaKgM2[0];
    const jy = this.inertiaKgM2[1];
    const jz = this.inertiaKgM2[2];
    const torque = out.torqueBodyNm;
    torque[0] = jx * (-g.attitudePerS2 * eRx - g.ratePerS * eWx) + (jz - jy) * wy * wz;
    torque[1] = jy * (-g.attitudePerS2 * eRy - g.ratePerS * eWy) + (jx - jz) * wz * wx;
    torque[2] = jz * (-g.yawPerS2 * eRz - g.yawRatePerS * eWz) + (jy - jx) * wx * wy;
    out.kind = 'thrustTorques';
  }
}

/** The `geometric-se3` controller kind. */
export const geometricSe3Factory: ControllerFactory = (context) => {
  const gains = Object.fromEntries(
    Object.entries(GEOMETRIC_SE3_GAINS).map(([name, spec]) => [name, context.gains[name] ?? spec.default]),
  ) as GeometricSe3Gains;
  return new GeometricSe3Controller(
    gains,
    context.airframe.massKg,
    context.airframe.inertiaKgM2,
    context.gravityMps2,
  );
};
