// The shadow DOM of <quatlab-slerp>: its parts (the `part` names the reference lists) and the
// elements the class finds by selector.
export const TEMPLATE = `
<div class="layout" part="layout">
  <div class="controls" part="controls">
    <button type="button" class="play" part="play-button" aria-pressed="false">▶ Play</button>
    <label class="u-label" for="u">u</label>
    <input type="range" id="u" name="u" min="0" max="1" step="0.01" value="0" part="slider"
      aria-label="u, the fraction of the way from q₁ to q₂" />
    <output class="u-value" for="u" aria-live="off">0.00</output>
  </div>
  <form class="options" part="options" novalidate>
    <label><input type="checkbox" name="loop" /> loop</label>
    <label>speed
      <select name="speed" aria-label="speed">
        <option value="0.25">¼×</option>
        <option value="0.5">½×</option>
        <option value="1" selected>1×</option>
        <option value="2">2×</option>
      </select>
    </label>
    <label><input type="checkbox" name="shortest" checked /> shortest path</label>
    <span class="dot-sign" part="dot-sign"></span>
    <label><input type="checkbox" name="compare" /> compare with nlerp</label>
    <fieldset class="drag">
      <legend>drag turns</legend>
      <label><input type="radio" name="drag" value="view" checked /> the view</label>
      <label><input type="radio" name="drag" value="from" /> q₁</label>
      <label><input type="radio" name="drag" value="to" /> q₂</label>
    </fieldset>
  </form>
  <p class="alert" role="alert" part="alert"></p>
  <p class="refused" hidden></p>
  <p class="note" part="note"></p>
  <figure class="view" part="view">
    <canvas tabindex="0" part="canvas" role="img"
      aria-label="3D view: the body at slerp(q₁, q₂, u), ghosts at q₁ and q₂, and the path of its x axis tip"></canvas>
    <p class="no-webgl" hidden>The 3D view needs WebGL, which this browser does not offer. The formula is complete without it.</p>
    <figcaption>
      <ul class="legend" part="legend">
        <li data-key="body"><span class="swatch body"></span>body at <span class="math">q(u)</span></li>
        <li data-key="ghosts"><span class="swatch ghost"></span>ghosts at <span class="math">q₁, q₂</span></li>
        <li data-key="slerp"><span class="swatch slerp"></span>path of the x tip, dots every 0.1 of u</li>
        <li data-key="nlerp" hidden><span class="swatch nlerp"></span>nlerp (outline and dots)</li>
        <li data-key="axis"><span class="swatch axis"></span>axis <span class="math">n</span></li>
      </ul>
      <p class="hint">The quaternion moves on a great circle of the unit sphere in 4D; the body turns about one fixed axis n,
        so a body point moves on a circle about n. Drag or use the arrow keys on the view (Space plays).</p>
    </figcaption>
  </figure>
  <figure class="plot" part="plot" hidden>
    <figcaption>Above: the angle turned from q₁ against u. Slerp (solid) is a straight line, constant angular speed;
      nlerp (dashed) is not, though the two are often close. Below: nlerp − slerp, on its own scale, so that even a small difference shows.</figcaption>
    <p class="plot-difference" part="plot-difference"></p>
    <p class="plot-note"></p>
  </figure>
  <section class="formula" part="formula" aria-label="the slerp formula with the current values"></section>
</div>`;
