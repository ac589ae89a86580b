/**
 * The drone's side of the controller contract (control/controller.ts): it shows the controller the
 * drone's state and the command layer's setpoint every control period, turns what the controller
 * returns into rotor speed commands (directly, through the shared allocation, or through the rate loop
 * and the allocation), and catches a controller that throws or returns non-finite values: the drone
 * then flies on with the paper's cascade and the simulation lands it (a safe stop).
 */
import { ALLOCATE_DENSITY, ALLOCATE_THRUST, BodyRateLoop, ThrustAllocation } from '../control/allocation.ts';
import { CascadeController } from '../control/cascade.ts';
import {
  createControllerOutput,
  type Controller,
  type ControllerInput,
  type ControllerOutput,
  type ControllerSetpoint,
  type ControllerState,
} from '../control/controller.ts';
import { wrapPi } from '../math/angles.ts';
import { yawFromQuaternion } from '../math/quaternion.ts';
import { REFERENCE_DENSITY_KG_PER_M3 } from '../vehicle/airframe.ts';
import type { VehicleModel } from '../vehicle/model.ts';
import { PX, QW, ROTOR0, VX, WX } from '../vehicle/state.ts';
import type { CommandSetpoint } from '../tasks/setpoint.ts';

type Mutable<T> = { -readonly [K in keyof T]: T[K] };

/** The name the fallback controller goes by. */
export const FALLBACK_CONTROLLER_KIND = 'paper-table4';

export class FlightControl {
  /** Measured heading, unwrapped (continuous through ±π) in the turns count of the setpoint's yaw, rad. */
  headingUnwrappedRad = 0;
  /** Why the controller failed, until the simulation takes it (`takeFault`). */
  private fault: string | undefined;
  private lastHeadingRad = 0;
  private readonly stateView: Mutable<ControllerState> & { headingUnwrappedRad: number };
  private readonly setpointView: Mutable<ControllerSetpoint> & {
    positionWorldM: Float64Array;
    velocityFeedForwardWorldMps: Float64Array;
    accelerationFeedForwardWorldMps2: Float64Array;
    stickVelocityHeadingMps: Float64Array;
  };
  private readonly input: Mutable<ControllerInput>;
  private readonly output: ControllerOutput = createControllerOutput();
  private allocation: ThrustAllocation | undefined;
  /** Whether the controller is the fallback installed after a fault. */
  private usingFallback = false;
  /** Whether the last fault installed the fallback (false: the fallback itself failed). */
  private fellBack = false;
  private rateLoop: BodyRateLoop | undefined;

  constructor(
    private readonly model: VehicleModel,
    state: Float64Array,
    private controller: Controller,
    /** The kind the scene chose; becomes the fallback's after a fault. */
    public kind: string,
    periodS: number,
  ) {
    this.stateView = {
      positionWorldM: state.subarray(PX, PX + 3),
      velocityWorldMps: state.subarray(VX, VX + 3),
      attitudeWxyz: state.subarray(QW, QW + 4),
      bodyRatesRadPerS: state.subarray(WX, WX + 3),
      rotorSpeedsRadPerS: state.subarray(ROTOR0, ROTOR0 + 4),
      headingUnwrappedRad: 0,
    };
    this.setpointView = {
      mode: 'position',
      positionWorldM: new Float64Array(3),
      velocityFeedForwardWorldMps: new Float64Array(3),
      accelerationFeedForwardWorldMps2: new Float64Array(3),
      stickVelocityHeadingMps: new Float64Array(3),
      yawRad: 0,
      yawRateRadPerS: 0,
      speedLimitMps: 0,
      descentRateMps: 0,
    };
    this.input = {
      timeS: 0,
      periodS,
      state: this.stateView,
      setpoint: this.setpointView,
      airframe: model.airframe,
      airDensityKgPerM3: REFERENCE_DENSITY_KG_PER_M3,
    };
  }

  /** Re-reads the heading (its unwrapped count starts again at the wrapped value). */
  syncHeading(): void {
    const yaw = yawFromQuaternion(this.stateView.attitudeWxyz, 0);
    this.lastHeadingRad = yaw;
    this.headingUnwrappedRad = yaw;
  }

  /** Starts the controller afresh (the drone entered `flying`). */
  reset(setpoint: CommandSetpoint): void {
    this.syncHeading();
    this.fill(setpoint, 0, 1);
    try {
      this.controller.reset(this.input);
    } catch (e) {
      this.failWith(this.threw(e));
      return;
    }
    this.checkOutput();
  }

  /** Records a fault found outside a control period (a controller that could not be built). */
  reportFault(reason: string): void {
    this.fault = reason;
  }

  /** The fault since the last call, if any (the simulation reports it and lands the drone). */
  takeFault(): string | undefined {
    const f = this.fault;
    this.fault = undefined;
    return f;
  }

  /** One control period: writes the rotor speed commands, rad/s. */
  update(setpoint: CommandSetpoint, timeS: number, densityRatio: number, rotorCommand: Float64Array): void {
    const yaw = yawFromQuaternion(this.stateView.attitudeWxyz, 0);
    this.headingUnwrappedRad += wrapPi(yaw - this.lastHeadingRad);
    this.lastHeadingRad = yaw;
    this.fill(setpoint, timeS, densityRatio);
    const out = this.output;
    // The controller's call guarded without a closure (none allocated per period).
    let ok = true;
    try {
      this.controller.update(this.input, out);
    } catch (e) {
      this.failWith(this.threw(e));
      ok = false;
    }
    if (!ok || !this.checkOutput()) {
      if (this.fellBack) this.update(setpoint, timeS, densityRatio, rotorCommand);
      else rotorCommand.fill(0);
      return;
    }
    const density = this.input.airDensityKgPerM3;
    if (out.kind === 'rotorSpeeds') {
      rotorCommand.set(out.rotorSpeedsRadPerS);
    } else {
      if (out.kind === 'thrustRates') {
        this.rateLoop ??= new BodyRateLoop(this.model);
        this.rateLoop.torques(out.bodyRatesRadPerS, this.stateView.bodyRatesRadPerS, out.torqueBodyNm);
      }
      this.allocation ??= new ThrustAllocation(this.model);
      const allocation = this.allocation;
      allocation.args[ALLOCATE_THRUST] = out.collectiveThrustN;
      allocation.args[ALLOCATE_DENSITY] = density;
      allocation.allocateArgs(out.torqueBodyNm, rotorCommand);
    }
    const wMax = this.model.maxRotorSpeedRadPerS;
    for (let i = 0; i < 4; i++) {
      const w = rotorCommand[i] ?? Number.NaN;
      if (!Number.isFinite(w)) {
        this.failWith(`controller '${this.kind}' returned a rotor speed that is not a number`);
        if (this.fellBack) this.update(setpoint, timeS, densityRatio, rotorCommand);
        else rotorCommand.fill(0);
        return;
      }
      rotorCommand[i] = w < 0 ? 0 : w > wMax ? wMax : w;
    }
  }

  /** Copies the command layer's setpoint into the contract's form. */
  private fill(sp: CommandSetpoint, timeS: number, densityRatio: number): void {
    const v = this.setpointView;
    v.mode = sp.mode;
    v.positionWorldM[0] = sp.targetX;
    v.positionWorldM[1] = sp.targetY;
    v.positionWorldM[2] = sp.targetZ;
    v.velocityFeedForwardWorldMps[0] = sp.feedForwardVelocityX;
    v.velocityFeedForwardWorldMps[1] = sp.feedForwardVelocityY;
    v.velocityFeedForwardWorldMps[2] = sp.feedForwardVelocityZ;
    v.accelerationFeedForwardWorldMps2[0] = sp.feedForwardAccelerationX;
    v.accelerationFeedForwardWorldMps2[1] = sp.feedForwardAccelerationY;
    v.accelerationFeedForwardWorldMps2[2] = sp.feedForwardAccelerationZ;
    v.stickVelocityHeadingMps[0] = sp.stickForwardMps;
    v.stickVelocityHeadingMps[1] = sp.stickLeftMps;
    v.stickVelocityHeadingMps[2] = sp.stickUpMps;
    v.yawRad = sp.targetYawRad;
    v.yawRateRadPerS = sp.yawRateRadPerS;
    v.speedLimitMps = sp.speedLimitMps;
    v.descentRateMps = sp.descentRateMps;
    this.stateView.headingUnwrappedRad = this.headingUnwrappedRad;
    this.input.timeS = timeS;
    this.input.airDensityKgPerM3 = densityRatio * REFERENCE_DENSITY_KG_PER_M3;
  }

  /** The fault of a controller that threw `e`. */
  private threw(e: unknown): string {
    return `controller '${this.kind}' threw: ${e instanceof Error ? e.message : String(e)}`;
  }

  /** Whether the output's values of its kind are finite; if not, swaps in the fallback. */
  private checkOutput(): boolean {
    const out = this.output;
    const kind = out.kind;
    const values =
      kind === 'rotorSpeeds'
        ? out.rotorSpeedsRadPerS
        : kind === 'thrustTorques'
          ? out.torqueBodyNm
          : out.bodyRatesRadPerS;
    let finite = kind === 'rotorSpeeds' || Number.isFinite(out.collectiveThrustN);
    for (let i = 0; i < values.length; i++) finite &&= Number.isFinite(values[i]);
    if (!finite) {
      this.failWith(`controller '${this.kind}' returned a value that is not a number`);
      return false;
    }
    return true;
  }

  /**
   * Records the fault and swaps in the paper's cascade. If the cascade itself was what failed (a state
   * no controller can fly), there is nothing safer: `fellBack` stays false and the motors are cut.
   */
  private failWith(reason: string): void {
    this.fault = reason;
    this.fellBack = !this.usingFallback;
    if (!this.fellBack) return;
    this.usingFallback = true;
    this.controller = new CascadeController(this.model);
    this.kind = FALLBACK_CONTROLLER_KIND;
    this.controller.reset(this.input);
  }
}
