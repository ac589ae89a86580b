/**
 * Battery: charge drains with electrical power. Shaft power of each rotor is its counter-torque times
 * its speed, P = (ρ/ρ0)·K_Q·ω³ (paper eq. 12 × ω); electrical power is the sum over the rotors divided by
 * the drive efficiency, plus the avionics. Hover, climbs and wind therefore cost what they should.
 */
import type { Airframe } from './airframe.ts';
import { BATTERY_POWER_ENTRIES, type Fleet } from './fleet.ts';
import { ROTOR0, STATE_SIZE } from './state.ts';

const JOULES_PER_WH = 3600;

/**
 * One drone's battery: energy left, J, drained every physics step (see the module comment) by
 * `drainBattery`. The energy lives in the fleet's `batteryEnergyJ` (`cell` is the drone's view of it).
 */
export class Battery {
  readonly capacityJ: number;

  constructor(
    airframe: Airframe,
    /** Where the energy lives: the fleet's slot of this drone (`Fleet.batteryEnergyJ`). */
    private readonly cell: Float64Array,
  ) {
    this.capacityJ = airframe.batteryWh * JOULES_PER_WH;
    this.energyJ = this.capacityJ;
  }

  /** Energy left, J. */
  get energyJ(): number {
    return this.cell[0] ?? 0;
  }
  set energyJ(joules: number) {
    this.cell[0] = joules;
  }

  /** Charge left, 0…100 %. */
  get percent(): number {
    return this.capacityJ > 0 ? (100 * this.energyJ) / this.capacityJ : 0;
  }

  get empty(): boolean {
    return this.energyJ <= 0;
  }
}

/**
 * Draws drone `d`'s energy for the step of `dtS` seconds just taken, at its rotor speeds after the
 * step. The power is recomputed only when the rotor speeds or the air change: under the zero-order
 * hold without a motor lag, once per control period.
 */
export function drainBattery(fleet: Fleet, d: number, dtS: number): void {
  const state = fleet.state;
  const cache = fleet.batteryPower;
  const so = d * STATE_SIZE + ROTOR0;
  const co = d * BATTERY_POWER_ENTRIES;
  const densityRatio = fleet.densityRatio[d] ?? 1;
  if (
    densityRatio !== cache[co + 4] ||
    state[so] !== cache[co] ||
    state[so + 1] !== cache[co + 1] ||
    state[so + 2] !== cache[co + 2] ||
    state[so + 3] !== cache[co + 3]
  )
    batteryPower(fleet, d, densityRatio);
  const energy = fleet.batteryEnergyJ;
  const left = (energy[d] ?? 0) - (cache[co + 5] ?? 0) * dtS;
  energy[d] = left > 0 ? left : 0;
}

/** Drone `d`'s electrical power at its rotor speeds and ρ/ρ0, into its cache entries. */
function batteryPower(fleet: Fleet, d: number, densityRatio: number): void {
  const model = fleet.models[d];
  if (model === undefined) return;
  const state = fleet.state;
  const cache = fleet.batteryPower;
  const so = d * STATE_SIZE + ROTOR0;
  const co = d * BATTERY_POWER_ENTRIES;
  // Shaft power Σ (ρ/ρ0)·K_Q·ω³ (paper eq. 12 × ω), then the drive efficiency and the avionics.
  let shaft = 0;
  for (let i = 0; i < 4; i++) {
    const w = state[so + i] ?? 0;
    shaft += densityRatio * model.torqueCoefficient * w * w * w;
    cache[co + i] = w;
  }
  const a = model.airframe;
  cache[co + 4] = densityRatio;
  cache[co + 5] = shaft / a.driveEfficiency + (shaft > 0 ? a.avionicsPowerW : 0);
}
