/**
 * The page UI's stylesheet, carried in the JavaScript and installed by `mountUi` as one `<style>`
 * per document: `createSimulator(element, { ui: true })` is styled in any host page, whether it loads
 * the built page, the library bundle, or the package through its own bundler. uPlot's own stylesheet
 * comes with the charts' lazy chunk (plotCharts.ts), placed before this one so the page's rules win.
 */
import pageCss from './styles.css?inline';

export const STYLE_ID = 'quadsim-styles';

/** Adds the UI's stylesheet to `doc` once. */
export function installStyles(doc: Document): void {
  if (doc.getElementById(STYLE_ID) !== null) return;
  const style = doc.createElement('style');
  style.id = STYLE_ID;
  style.textContent = pageCss;
  doc.head.append(style);
}
