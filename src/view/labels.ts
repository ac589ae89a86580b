/**
 * Drone id labels: one text atlas and one InstancedMesh of screen-facing quads (a single draw call
 * for any number of drones). The vertex shader places each quad a fixed number of CSS pixels above
 * its drone's projected centre, so labels keep their size at any distance.
 */
import {
  InstancedBufferAttribute,
  InstancedMesh,
  Matrix4,
  PlaneGeometry,
  type Scene,
  ShaderMaterial,
  Vector2,
  type Vector3,
} from 'three';
import { createTextAtlas, type TextAtlas } from './textAtlas.ts';

const CELL_W = 256;
const CELL_H = 64;
/** Drawn label height, CSS px (the atlas is drawn at twice that for sharpness). */
const LABEL_HEIGHT_PX = 20;
/** Gap between the drone's centre and the label's bottom, CSS px. */
const LIFT_PX = 12;

const _m = new Matrix4();

export interface Labels {
  setIds(ids: readonly string[]): void;
  /** Puts label `i` above `position` (three coordinates). */
  place(i: number, position: Vector3): void;
  commit(count: number): void;
  /** The viewport, CSS px (labels are sized in pixels). */
  resize(widthPx: number, heightPx: number): void;
  dispose(): void;
}

export function createLabels(scene: Scene): Labels {
  let geometry = new PlaneGeometry(1, 1);
  const material = new ShaderMaterial({
    transparent: true,
    depthTest: false,
    depthWrite: false,
    uniforms: {
      atlas: { value: null },
      viewport: { value: new Vector2(1, 1) },
      heightPx: { value: LABEL_HEIGHT_PX },
      liftPx: { value: LIFT_PX },
    },
    vertexShader: /* glsl */ `
      attribute vec4 cell;
      attribute float widthPx;
      uniform vec2 viewport;
      uniform float heightPx;
      uniform float liftPx;
      varying vec2 vUv;
      void main() {
        vec4 clip = projectionMatrix * modelViewMatrix * instanceMatrix * vec4(0.0, 0.0, 0.0, 1.0);
        vec2 px = vec2(position.x * widthPx, (position.y + 0.5) * heightPx + liftPx);
        clip.xy += px * 2.0 / viewport * clip.w;
        gl_Position = clip;
        // Only the drawn part of the cell (text width), left-aligned in it.
        float used = widthPx / heightPx * ${(CELL_H / CELL_W).toFixed(6)};
        vUv = vec2(cell.x + (position.x + 0.5) * cell.z * used, cell.y + (position.y + 0.5) * cell.w);
      }`,
    fragmentShader: /* glsl */ `
      uniform sampler2D atlas;
      varying vec2 vUv;
      void main() {
        vec4 c = texture2D(atlas, vUv);
        if (c.a < 0.02) discard;
        gl_FragColor = c;
        #include <colorspace_fragment>
      }`,
  });
  let atlas: TextAtlas | undefined;
  let mesh: InstancedMesh | undefined;
  let cells = new Float32Array(0);
  let widths = new Float32Array(0);

  function drop(): void {
    if (mesh !== undefined) {
      scene.remove(mesh);
      mesh.dispose();
      mesh = undefined;
    }
    // A fresh geometry per scene, so the old instanced attributes' GPU buffers are freed.
    geometry.dispose();
    geometry = new PlaneGeometry(1, 1);
    atlas?.dispose();
    atlas = undefined;
  }

  return {
    setIds(ids) {
      drop();
      const n = Math.max(1, ids.length);
      atlas = createTextAtlas(ids, {
        cellWidthPx: CELL_W,
        cellHeightPx: CELL_H,
        font: '600 40px system-ui, sans-serif',
        fill: '#ffffff',
        stroke: 'rgba(10,14,20,0.85)',
        align: 'left',
      });
      const uniform = material.uniforms['atlas'];
      if (uniform !== undefined) uniform.value = atlas.texture;
      cells = new Float32Array(4 * n);
      widths = new Float32Array(n);
      for (let i = 0; i < ids.length; i++) {
        atlas.cellUv(i, cells, 4 * i);
        widths[i] = ((atlas.textWidthPx[i] ?? CELL_W) * LABEL_HEIGHT_PX) / CELL_H;
      }
      geometry.setAttribute('cell', new InstancedBufferAttribute(cells, 4));
      geometry.setAttribute('widthPx', new InstancedBufferAttribute(widths, 1));
      mesh = new InstancedMesh(geometry, material, n);
      mesh.name = 'drone-labels';
      mesh.frustumCulled = false;
      mesh.renderOrder = 10;
      mesh.count = 0;
      scene.add(mesh);
    },
    place(i, position) {
      if (mesh === undefined || i >= mesh.instanceMatrix.count) return;
      mesh.setMatrixAt(i, _m.makeTranslation(position.x, position.y, position.z));
    },
    commit(count) {
      if (mesh === undefined) return;
      mesh.count = Math.max(0, Math.min(count, mesh.instanceMatrix.count));
      mesh.instanceMatrix.needsUpdate = true;
    },
    resize(widthPx, heightPx) {
      const uniform = material.uniforms['viewport'];
      if (uniform !== undefined) (uniform.value as Vector2).set(Math.max(1, widthPx), Math.max(1, heightPx));
    },
    dispose() {
      drop();
      geometry.dispose();
      material.dispose();
    },
  };
}
