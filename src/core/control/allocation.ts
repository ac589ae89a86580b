/**
 * The shared back end of controllers that do not command rotors themselves: control allocation
 * (collective thrust and body torques → rotor speeds) and a body-rate loop (desired rates → torques).
 *
 * Allocation inverts the rotor model the physics integrates (paper eqs. 4–5, 11–14): rotor i at
 * (xᵢ, yᵢ) from the CoG in body FLU gives thrust fᵢ = K_T·(ρ/ρ0)·ωᵢ² along +z and counter-torque
 * sᵢ·K_Q·(ρ/ρ0)·ωᵢ² about +z (sᵢ = +1 for the clockwise rotors 1 and 3), so
 *   T = Σ fᵢ,  τx = Σ yᵢ·fᵢ,  τy = −Σ xᵢ·fᵢ,  τz = Σ sᵢ·(K_Q/K_T)·fᵢ,
 * a 4×4 linear map inverted once per airframe. Saturation keeps attitude authority as the paper's
 * mixer does (§3.3.7): the collective moves first to fit roll and pitch, then the yaw torque is scaled
 * down to the room left (as PX4's allocator prioritises it); only what still does not fit is clipped.
 */
import { REFERENCE_DENSITY_KG_PER_M3 } from '../vehicle/airframe.ts';
import type { VehicleModel } from '../vehicle/model.ts';

/** Inverts a 4×4 row-major matrix; throws on a singular one (a degenerate airframe). */
function invert4(m: readonly number[]): Float64Array {
  const a = [...m];
  const inv = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  for (let col = 0; col < 4; col++) {
    let pivot = col;
    for (let r = col + 1; r < 4; r++)
      if (Math.abs(a[r * 4 + col] ?? 0) > Math.abs(a[pivot * 4 + col] ?? 0)) pivot = r;
    const p = a[pivot * 4 + col] ?? 0;
    if (Math.abs(p) < 1e-15) throw new RangeError('allocation: the rotor layout cannot produce every torque');
    for (let k = 0; k < 4; k++) {
      [a[col * 4 + k], a[pivot * 4 + k]] = [a[pivot * 4 + k] ?? 0, a[col * 4 + k] ?? 0];
      [inv[col * 4 + k], inv[pivot * 4 + k]] = [inv[pivot * 4 + k] ?? 0, inv[col * 4 + k] ?? 0];
    }
    for (let k = 0; k < 4; k++) {
      a[col * 4 + k] = (a[col * 4 + k] ?? 0) / p;
      inv[col * 4 + k] = (inv[col * 4 + k] ?? 0) / p;
    }
    for (let r = 0; r < 4; r++) {
      if (r === col) continue;
      const f = a[r * 4 + col] ?? 0;
      for (let k = 0; k < 4; k++) {
        a[r * 4 + k] = (a[r * 4 + k] ?? 0) - f * (a[col * 4 + k] ?? 0);
        inv[r * 4 + k] = (inv[r * 4 + k] ?? 0) - f * (inv[col * 4 + k] ?? 0);
      }
    }
  }
  return Float64Array.from(inv);
}

/** Where `ThrustAllocation.allocateArgs` reads the collective thrust (N) and the air density (kg/m³). */
export const ALLOCATE_THRUST = 0;
export const ALLOCATE_DENSITY = 1;

/** Allocation of one airframe: wrench (T, τx, τy, τz) → rotor speeds. */
export class ThrustAllocation {
  /** Row-major inverse of the wrench map: rotor thrusts (N) per unit of (T N, τx, τy, τz N·m). */
  private readonly inverse: Float64Array;
  private readonly thrust = new Float64Array(4);
  private readonly yawThrust = new Float64Array(4);
  /** `allocateArgs`'s numbers: the collective thrust, N, and the air density, kg/m³. */
  readonly args = new Float64Array(2);

  constructor(private readonly model: VehicleModel) {
    const ratio = model.torqueCoefficient / model.thrustCoefficient;
    const rows: number[] = [];
    for (let i = 0; i < 4; i++) rows.push(1);
    for (let i = 0; i < 4; i++) rows.push(model.rotorY[i] ?? 0);
    for (let i = 0; i < 4; i++) rows.push(-(model.rotorX[i] ?? 0));
    for (let i = 0; i < 4; i++) rows.push((model.spin[i] ?? 0) * ratio);
    this.inverse = invert4(rows);
  }

  /**
   * Writes the rotor speeds (rad/s) that produce collective thrust `thrustN` along body +z and body
   * torques `torqueBodyNm` (N·m) in air of `densityKgPerM3`, saturating to [0, ω_max]: the collective
   * gives way to roll and pitch, the yaw torque to both.
   */
  allocate(
    thrustN: number,
    torqueBodyNm: ArrayLike<number>,
    densityKgPerM3: number,
    out: Float64Array,
  ): void {
    this.args[ALLOCATE_THRUST] = thrustN;
    this.args[ALLOCATE_DENSITY] = densityKgPerM3;
    this.allocateArgs(torqueBodyNm, out);
  }

  /**
   * `allocate` with the thrust and the density at `args[ALLOCATE_THRUST]` and
   * `args[ALLOCATE_DENSITY]` (set them first): no number passed as an argument, which V8 boxes
   * (allocates) when it does not inline the call.
   */
  allocateArgs(torqueBodyNm: ArrayLike<number>, out: Float64Array): void {
    const thrustN = this.args[ALLOCATE_THRUST] ?? 0;
    const densityKgPerM3 = this.args[ALLOCATE_DENSITY] ?? 0;
    const inv = this.inverse;
    const f = this.thrust;
    const yaw = this.yawThrust;
    const tx = torqueBodyNm[0] ?? 0;
    const ty = torqueBodyNm[1] ?? 0;
    const tz = torqueBodyNm[2] ?? 0;
    for (let i = 0; i < 4; i++) {
      const o = i * 4;
      f[i] = (inv[o] ?? 0) * thrustN + (inv[o + 1] ?? 0) * tx + (inv[o + 2] ?? 0) * ty;
      yaw[i] = (inv[o + 3] ?? 0) * tz;
    }
    const kT = this.model.thrustCoefficient * (densityKgPerM3 / REFERENCE_DENSITY_KG_PER_M3);
    const wMax = this.model.maxRotorSpeedRadPerS;
    const fMax = kT * wMax * wMax;
    // Roll and pitch first: equal thrust on every rotor changes only the collective, spend it to fit them.
    let high = -Infinity;
    let low = Infinity;
    for (let i = 0; i < 4; i++) {
      const v = f[i] ?? 0;
      if (v > high) high = v;
      if (v < low) low = v;
    }
    let shift = 0;
    if (high > fMax && low > 0) shift = -Math.min(high - fMax, low);
    else if (low < 0 && high < fMax) shift = Math.min(-low, fMax - high);
    // Then as much of the yaw torque as the rotors still have room for (a quadrotor's yaw authority is
    // a few per cent of its tilt authority; a full yaw demand must not cost lift or tilt).
    let yawShare = 1;
    for (let i = 0; i < 4; i++) {
      const base = (f[i] ?? 0) + shift;
      const dy = yaw[i] ?? 0;
      if (dy > 0 && base + dy > fMax) yawShare = Math.min(yawShare, Math.max(0, (fMax - base) / dy));
      else if (dy < 0 && base + dy < 0) yawShare = Math.min(yawShare, Math.max(0, -base / dy));
    }
    for (let i = 0; i < 4; i++) {
      const v = (f[i] ?? 0) + shift + yawShare * (yaw[i] ?? 0);
      out[i] = v <= 0 ? 0 : v >= fMax ? wMax : Math.sqrt(v / kT);
    }
  }
}

/**
 * The shared body-rate loop of `thrustRates` controllers: τ = J·K_ω·(Ω_d − Ω) + Ω × J·Ω, a
 * proportional rate loop with the gyroscopic term cancelled. `rateGainPerS` (K_ω, 1/s) sets its
 * bandwidth; the default 20 /s suits a 20 ms control period (K_ω·T = 0.4).
 */
export class BodyRateLoop {
  constructor(
    private readonly model: VehicleModel,
    private readonly rateGainPerS = 20,
  ) {}

  /** Body torques (N·m) into `out` from desired and measured body rates (rad/s). */
  torques(desiredRadPerS: ArrayLike<number>, measuredRadPerS: ArrayLike<number>, out: Float64Array): void {
    const { jx, jy, jz } = this.model;
    const p = measuredRadPerS[0] ?? 0;
    const q = measuredRadPerS[1] ?? 0;
    const r = measuredRadPerS[2] ?? 0;
    const k = this.rateGainPerS;
    out[0] = jx * k * ((desiredRadPerS[0] ?? 0) - p) + (jz - jy) * q * r;
    out[1] = jy * k * ((desiredRadPerS[1] ?? 0) - q) + (jx - jz) * r * p;
    out[2] = jz * k * ((desiredRadPerS[2] ?? 0) - r) + (jy - jx) * p * q;
  }
}
