/**
 * Short trails behind the drones: one LineSegments over one fixed BufferGeometry, a ring of
 * SEGMENTS segments per drone, written in place. A segment is added when a drone has moved
 * MIN_STEP_M since the last one; each vertex carries the simulated time it was written, and the
 * shader fades it out over `lifeS` seconds, so hovering drones' trails fade away and nothing is
 * rewritten to age them.
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  DynamicDrawUsage,
  LineSegments,
  type Scene,
  ShaderMaterial,
  type Vector3,
} from 'three';

/** Segments per drone. */
export const SEGMENTS = 64;
/** Distance between trail points, m. */
const MIN_STEP_M = 0.08;
/** Stamp of an unwritten vertex (always faded out). */
const NEVER = -1e9;

export interface Trails {
  /** Resizes for `droneCount` drones and clears every trail. */
  reset(droneCount: number): void;
  /** Clears every trail (e.g. when simulated time went back). */
  clear(): void;
  /** Offers drone `i`'s position (three coordinates) at simulated time `timeS`. */
  push(i: number, position: Vector3, timeS: number): void;
  /** After pushing: uploads what changed, draws `count` drones' trails, fades at `timeS`. */
  commit(count: number, timeS: number): void;
  dispose(): void;
}

export function createTrails(scene: Scene, lifeS: number): Trails {
  const material = new ShaderMaterial({
    transparent: true,
    depthWrite: false,
    uniforms: {
      now: { value: 0 },
      life: { value: Math.max(0.1, lifeS) },
      colour: { value: new Color(0xfff3b0) },
    },
    vertexShader: /* glsl */ `
      attribute float stamp;
      uniform float now;
      uniform float life;
      varying float vFade;
      void main() {
        vFade = 1.0 - clamp((now - stamp) / life, 0.0, 1.0);
        gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
      }`,
    fragmentShader: /* glsl */ `
      uniform vec3 colour;
      varying float vFade;
      void main() {
        if (vFade <= 0.0) discard;
        gl_FragColor = vec4(colour, 0.85 * vFade);
        #include <colorspace_fragment>
      }`,
  });
  let geometry = new BufferGeometry();
  const lines = new LineSegments(geometry, material);
  lines.name = 'drone-trails';
  lines.frustumCulled = false;
  scene.add(lines);

  let positions = new Float32Array(0);
  let stamps = new Float32Array(0);
  /** Per drone: last trail point (x, y, z) and its time; head segment index; has a point. */
  let last = new Float64Array(0);
  let head = new Int32Array(0);
  let started = new Uint8Array(0);
  let dirty = false;
  let drones = 0;

  function allocate(n: number): void {
    drones = n;
    positions = new Float32Array(Math.max(1, n) * SEGMENTS * 2 * 3);
    stamps = new Float32Array(Math.max(1, n) * SEGMENTS * 2).fill(NEVER);
    last = new Float64Array(Math.max(1, n) * 4);
    head = new Int32Array(Math.max(1, n));
    started = new Uint8Array(Math.max(1, n));
    geometry.dispose();
    geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(positions, 3).setUsage(DynamicDrawUsage));
    geometry.setAttribute('stamp', new BufferAttribute(stamps, 1).setUsage(DynamicDrawUsage));
    geometry.setDrawRange(0, 0);
    lines.geometry = geometry;
  }
  allocate(0);

  return {
    reset(droneCount) {
      allocate(droneCount);
    },
    clear() {
      stamps.fill(NEVER);
      started.fill(0);
      dirty = true;
    },
    push(i, p, timeS) {
      if (i < 0 || i >= drones) return;
      const o = 4 * i;
      if (started[i] === 0) {
        started[i] = 1;
        last[o] = p.x;
        last[o + 1] = p.y;
        last[o + 2] = p.z;
        last[o + 3] = timeS;
        return;
      }
      const dx = p.x - (last[o] ?? 0);
      const dy = p.y - (last[o + 1] ?? 0);
      const dz = p.z - (last[o + 2] ?? 0);
      if (dx * dx + dy * dy + dz * dz < MIN_STEP_M * MIN_STEP_M) return;
      const h = head[i] ?? 0;
      const v = (i * SEGMENTS + h) * 2; // first vertex of the segment
      positions[3 * v] = last[o] ?? 0;
      positions[3 * v + 1] = last[o + 1] ?? 0;
      positions[3 * v + 2] = last[o + 2] ?? 0;
      positions[3 * v + 3] = p.x;
      positions[3 * v + 4] = p.y;
      positions[3 * v + 5] = p.z;
      stamps[v] = last[o + 3] ?? timeS;
      stamps[v + 1] = timeS;
      head[i] = (h + 1) % SEGMENTS;
      last[o] = p.x;
      last[o + 1] = p.y;
      last[o + 2] = p.z;
      last[o + 3] = timeS;
      dirty = true;
    },
    commit(count, timeS) {
      const now = material.uniforms['now'];
      if (now !== undefined) now.value = timeS;
      geometry.setDrawRange(0, Math.max(0, Math.min(count, drones)) * SEGMENTS * 2);
      if (dirty) {
        dirty = false;
        const pos = geometry.getAttribute('position');
        const st = geometry.getAttribute('stamp');
        if (pos instanceof BufferAttribute) pos.needsUpdate = true;
        if (st instanceof BufferAttribute) st.needsUpdate = true;
      }
    },
    dispose() {
      scene.remove(lines);
      geometry.dispose();
      material.dispose();
    },
  };
}
