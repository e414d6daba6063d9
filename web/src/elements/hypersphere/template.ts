// The shadow DOM of <quatlab-hypersphere>: its parts (the `part` names the reference lists) and the
// elements the class finds by selector.
export const TEMPLATE = `
<div class="layout" part="layout">
  <div class="controls" part="controls">
    <button type="button" class="play" part="play-button" aria-pressed="false">▶ Play</button>
    <label class="t-label" for="t">u</label>
    <input type="range" id="t" name="t" min="0" max="1" step="0.01" value="0" part="slider" />
    <output class="t-value" for="t">0.00</output>
  </div>
  <p class="readout" part="readout"></p>
  <p class="alert" role="alert" part="alert"></p>
  <p class="refused" hidden></p>
  <p class="note" part="note"></p>
  <figure class="view" part="view">
    <div class="canvases">
      <canvas class="s3" tabindex="0" part="canvas" role="img"></canvas>
      <canvas class="body-view" tabindex="0" part="body-canvas" role="img"></canvas>
    </div>
    <p class="no-webgl" hidden>The 3D view needs WebGL, which this browser does not offer. The readout above gives the same values.</p>
    <figcaption>
      <ul class="legend" part="legend">
        <li><span class="swatch sphere"></span>unit sphere (pure quaternions)</li>
        <li><span class="swatch x"></span><span class="swatch y"></span><span class="swatch z"></span>great circles 1–i, 1–j, 1–k</li>
        <li data-key="ends"><span class="swatch ends"></span><span class="math">q₁, q₂</span></li>
        <li data-key="current"><span class="swatch current"></span><span><span class="math">q</span> (at the edge of the view when farther out)</span></li>
        <li data-key="antipode"><span class="swatch antipode"></span><span class="math">−q₁, −q₂</span>: the same rotations</li>
        <li data-key="short"><span class="swatch short"></span>the arc slerp takes</li>
        <li data-key="long"><span class="swatch long"></span>the rest of the great circle</li>
      </ul>
      <p class="caption" part="caption"></p>
      <p class="hint">Drag, or focus a view and use the arrow keys, to turn it; Space plays and pauses.</p>
    </figcaption>
  </figure>
</div>`;
