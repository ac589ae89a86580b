/**
 * Text drawn once into one canvas texture (an atlas of equal cells), so that many labels cost one
 * texture and one draw call. Cells are addressed by index; UVs have their origin at the bottom left
 * (three's flipY default).
 */
import { CanvasTexture, LinearFilter, SRGBColorSpace } from 'three';

export interface TextAtlas {
  readonly texture: CanvasTexture;
  /** Cell size in canvas pixels. */
  readonly cellWidthPx: number;
  readonly cellHeightPx: number;
  /** Width of each text as drawn, canvas pixels (at most the cell width). */
  readonly textWidthPx: readonly number[];
  /** Writes the UV rectangle (u0, v0, width, height) of cell `index` into `out` at `offset`. */
  cellUv(index: number, out: Float32Array, offset: number): void;
  dispose(): void;
}

export interface AtlasStyle {
  readonly cellWidthPx: number;
  readonly cellHeightPx: number;
  /** CSS font, e.g. "600 28px system-ui". */
  readonly font: string;
  readonly fill: string;
  /** Outline colour, or undefined for none. */
  readonly stroke: string | undefined;
  /** Where the text sits in its cell. */
  readonly align: 'center' | 'left';
}

/** Draws `texts` into a new atlas (at least one cell, so the texture is never empty). */
export function createTextAtlas(texts: readonly string[], style: AtlasStyle): TextAtlas {
  const count = Math.max(1, texts.length);
  const cols = Math.max(1, Math.min(count, Math.floor(2048 / style.cellWidthPx)));
  const rows = Math.ceil(count / cols);
  const canvas = document.createElement('canvas');
  canvas.width = cols * style.cellWidthPx;
  canvas.height = rows * style.cellHeightPx;
  const ctx = canvas.getContext('2d');
  const widths: number[] = [];
  if (ctx !== null) {
    ctx.font = style.font;
    ctx.textBaseline = 'middle';
    ctx.textAlign = style.align;
    ctx.lineJoin = 'round';
    ctx.lineWidth = Math.max(2, style.cellHeightPx / 7);
    texts.forEach((text, i) => {
      const cx = (i % cols) * style.cellWidthPx;
      const cy = Math.floor(i / cols) * style.cellHeightPx;
      const x = style.align === 'center' ? cx + style.cellWidthPx / 2 : cx + 4;
      const y = cy + style.cellHeightPx / 2;
      const maxWidth = style.cellWidthPx - 8;
      if (style.stroke !== undefined) {
        ctx.strokeStyle = style.stroke;
        ctx.strokeText(text, x, y, maxWidth);
      }
      ctx.fillStyle = style.fill;
      ctx.fillText(text, x, y, maxWidth);
      widths.push(Math.min(maxWidth, ctx.measureText(text).width) + 8);
    });
  }
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  texture.minFilter = LinearFilter;
  texture.generateMipmaps = false;
  return {
    texture,
    cellWidthPx: style.cellWidthPx,
    cellHeightPx: style.cellHeightPx,
    textWidthPx: widths,
    cellUv(index, out, offset) {
      const col = index % cols;
      const row = Math.floor(index / cols);
      out[offset] = col / cols;
      out[offset + 1] = 1 - (row + 1) / rows;
      out[offset + 2] = 1 / cols;
      out[offset + 3] = 1 / rows;
    },
    dispose() {
      texture.dispose();
    },
  };
}
