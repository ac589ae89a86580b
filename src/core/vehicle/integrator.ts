/**
 * Fixed-step classical Runge–Kutta (RK4) integration of every drone's rigid-body state (fleet.ts).
 * Inputs (rotor commands, air velocity, density, thrust factors) are held over the step: the
 * zero-order hold between the 20 ms controller and the physics step (default 1 ms). One loop over the
 * drones: each drone's rotor speeds (the motor lag) and rotor block, then its four RK4 stages back to
 * back on locals (dynamics.ts `rigidStep`: no stage vectors). Allocates nothing.
 */
import { rigidStep, STEP_DT, STEP_HALF, STEP_SIXTH } from './dynamics.ts';
import { prepareRotors, R_ACCELERATION, R_END, R_SPEED, ROTOR_BLOCK, rotorsPrepared } from './rotorBlock.ts';
import { MOTOR_LAG_ENTRIES, type Fleet } from './fleet.ts';
import type { VehicleModel } from './model.ts';
import { ROTOR0, STATE_SIZE } from './state.ts';

/** The step `rigidStep` runs: dt, dt/2, dt/6 (`STEP_DT` …), set once per `integrateFleet`. */
const _step = new Float64Array(3);
/** Unused by `rigidStep`'s full step (its derivative-only mode writes there). */
const _unused = new Float64Array(STATE_SIZE);

/**
 * Advances every drone `d` in [fromDrone, toDrone) (default: all) with `fleet.integrate[d] === 1` by
 * `dtS` seconds, in place (module comment). Reads and writes only those drones' slices of the fleet's
 * buffers (and this module's scratch): disjoint ranges give the same result in any order, and may run
 * on other threads over a fleet on shared storage (fleet.ts, `FleetStorage`), each thread with its own
 * copy of this module.
 */
export function integrateFleet(fleet: Fleet, dtS: number, fromDrone = 0, toDrone = fleet.count): void {
  const state = fleet.state;
  const blocks = fleet.rotorBlocks;
  const air = fleet.airVelocityWorldMps;
  const density = fleet.densityRatio;
  const factors = fleet.rotorThrustFactor;
  const models = fleet.models;
  const gravity = fleet.gravityMps2;
  const integrate = fleet.integrate;
  const command = fleet.rotorCommandRadPerS;
  const lag = fleet.motorLag;
  const step = _step;
  const unused = _unused;
  step[STEP_DT] = dtS;
  step[STEP_HALF] = 0.5 * dtS;
  step[STEP_SIXTH] = dtS / 6;
  const end = toDrone < fleet.count ? toDrone : fleet.count;
  for (let d = fromDrone > 0 ? fromDrone : 0; d < end; d++) {
    const m = models[d];
    if (integrate[d] !== 1 || m === undefined) continue;
    const so = d * STATE_SIZE;
    const bo = d * ROTOR_BLOCK;
    if (m.motorTimeConstantS > 0) {
      rotorSpeeds(m, step, command, state, blocks, lag, d);
    } else {
      // No motor lag: the rotors turn at the command, held over the step.
      const co = 4 * d;
      for (let i = 0; i < 4; i++) {
        const c = command[co + i] ?? 0;
        blocks[bo + R_SPEED + i] = c;
        blocks[bo + R_ACCELERATION + i] = 0;
        blocks[bo + R_END + i] = c;
      }
    }
    if (!rotorsPrepared(blocks, bo, density, factors, d)) prepareRotors(blocks, bo, m, density, factors, d);
    rigidStep(state, so, blocks, bo, m, air, density, gravity, d, step, 4, unused);
    const eo = bo + R_END;
    state[so + ROTOR0] = blocks[eo] ?? 0;
    state[so + ROTOR0 + 1] = blocks[eo + 1] ?? 0;
    state[so + ROTOR0 + 2] = blocks[eo + 2] ?? 0;
    state[so + ROTOR0 + 3] = blocks[eo + 3] ?? 0;
  }
}

/**
 * Drone `d`'s rotor speeds for this step, into its rotor block, when its airframe has a motor lag
 * (τ > 0; without one the speeds are the command: `integrateFleet`). The first-order motor lag
 * τ·ω̇ = ω_cmd − ω is solved exactly under the held command: ω(t) = ω_cmd + (ω0 − ω_cmd)·e^(−t/τ), so
 * the step's mean speed is ω_cmd + (ω0 − ω_cmd)·(τ/dt)·(1 − e^(−dt/τ)) and its mean acceleration
 * (ω(dt) − ω0)/dt. Explicit RK4 on the lag itself would diverge for τ below about a third of the step.
 */
function rotorSpeeds(
  m: VehicleModel,
  step: Float64Array,
  command: Float64Array,
  state: Float64Array,
  b: Float64Array,
  lag: Float64Array,
  d: number,
): void {
  const tauS = m.motorTimeConstantS;
  const bo = d * ROTOR_BLOCK;
  const co = 4 * d;
  const dtS = step[STEP_DT] ?? 0;
  const lo = MOTOR_LAG_ENTRIES * d;
  if (tauS !== lag[lo] || dtS !== lag[lo + 1]) {
    // e^(−dt/τ) and (τ/dt)·(1 − e^(−dt/τ)) are constants of the airframe and the step.
    const decay = Math.exp(-dtS / tauS);
    lag[lo] = tauS;
    lag[lo + 1] = dtS;
    lag[lo + 2] = decay;
    lag[lo + 3] = tauS / dtS;
    lag[lo + 4] = 1 - decay;
  }
  const decay = lag[lo + 2] ?? 0;
  const ratio = lag[lo + 3] ?? 0;
  const remainder = lag[lo + 4] ?? 0;
  const ro = d * STATE_SIZE + ROTOR0;
  for (let i = 0; i < 4; i++) {
    const c = command[co + i] ?? 0;
    const start = state[ro + i] ?? 0;
    const end = c + (start - c) * decay;
    // Evaluated in the same order as the formula above, so the result is the same to the bit.
    b[bo + R_SPEED + i] = c + (start - c) * ratio * remainder;
    b[bo + R_ACCELERATION + i] = (end - start) / dtS;
    b[bo + R_END + i] = end;
  }
}
