// The shadow DOM of <quatlab-rotation>: its parts (the `part` names the reference lists) and the
// elements the class finds by selector.
export const TEMPLATE = `
<div class="layout" part="layout">
  <form class="inputs" part="inputs" novalidate>
    <p class="convention" data-mode="compose" hidden>q = q₁ q₂: q₂ is applied first, then q₁ (r = q₁ (q₂ p q₂⁻¹) q₁⁻¹).</p>
    <fieldset class="kind">
      <legend>Rotation given as</legend>
      <label><input type="radio" name="kind" value="axis-angle" checked /> axis and angle</label>
      <label><input type="radio" name="kind" value="quaternion" /> quaternion</label>
    </fieldset>
    <fieldset class="axis-angle" data-for="axis-angle">
      <legend>Axis <span class="math">n<span data-mode="compose" hidden>₁</span></span><span data-mode="compose" hidden> of q₁ (applied second)</span></legend>
      <label>x <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="axis-x" data-increment="0.1" /></label>
      <label>y <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="axis-y" data-increment="0.1" /></label>
      <label>z <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="axis-z" data-increment="0.1" /></label>
    </fieldset>
    <fieldset class="angle" data-for="axis-angle">
      <legend>Angle <span class="math">θ<span data-mode="compose" hidden>₁</span></span><span data-mode="compose" hidden> of q₁</span></legend>
      <input type="range" name="angle-slider" aria-label="angle θ" />
      <label class="sr-only" for="angle-number">angle θ, value</label>
      <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="angle-number" id="angle-number" data-increment="1" />
      <select name="angle-unit" aria-label="angle unit">
        <option value="deg">°</option>
        <option value="rad">rad</option>
      </select>
      <output name="angle-other" class="muted" aria-live="off"></output>
    </fieldset>
    <fieldset class="quaternion" data-for="quaternion" hidden>
      <legend>Quaternion <span class="math">q<span data-mode="compose" hidden>₁</span> = w + xi + yj + zk</span><span data-mode="compose" hidden> (applied second)</span></legend>
      <label>w <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="q-w" data-increment="0.1" /></label>
      <label>x <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="q-x" data-increment="0.1" /></label>
      <label>y <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="q-y" data-increment="0.1" /></label>
      <label>z <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="q-z" data-increment="0.1" /></label>
    </fieldset>
    <fieldset class="axis-angle second" data-mode="compose" hidden>
      <legend>Axis <span class="math">n₂</span> of q₂ (applied first)</legend>
      <label>x <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="axis2-x" data-increment="0.1" /></label>
      <label>y <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="axis2-y" data-increment="0.1" /></label>
      <label>z <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="axis2-z" data-increment="0.1" /></label>
    </fieldset>
    <fieldset class="angle second" data-mode="compose" hidden>
      <legend>Angle <span class="math">θ₂</span> of q₂</legend>
      <label>θ₂ <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="angle2-number" data-increment="1" /></label>
      <output name="angle2-unit" class="muted" aria-live="off"></output>
    </fieldset>
    <fieldset class="vector">
      <legend>Vector <span class="math">v</span></legend>
      <label>x <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="v-x" data-increment="0.1" /></label>
      <label>y <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="v-y" data-increment="0.1" /></label>
      <label>z <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" class="number" name="v-z" data-increment="0.1" /></label>
    </fieldset>
    <label class="compare"><input type="checkbox" name="compare" /> compare with q p q*</label>
  </form>
  <p class="alert" role="alert" part="alert"></p>
  <p class="refused" hidden></p>
  <p class="print-summary" part="print-summary"></p>
  <figure class="view" part="view">
    <canvas tabindex="0" part="canvas" role="img"></canvas>
    <p class="no-webgl" hidden>The 3D view needs WebGL, which this browser does not offer. The derivation below is complete without it.</p>
    <figcaption>
      <ul class="legend" part="legend">
        <li data-key="v"><span class="swatch v"></span><span class="math">v</span> (as <span class="math">p = (0, v)</span>)</li>
        <li data-key="r"><span class="swatch r"></span><span class="math">r = q p q⁻¹</span> (as a vector)</li>
        <li data-key="axis"><span class="swatch axis"></span>axis <span class="math">n</span></li>
        <li data-key="arc"><span class="swatch arc"></span>sweep</li>
        <li data-key="scaled" hidden><span class="swatch scaled"></span><span class="math">q p q*</span></li>
        <li data-key="mid" hidden><span class="swatch mid"></span><span class="math">q₂ p q₂⁻¹</span> (after q₂)</li>
        <li data-key="axis2" hidden><span class="swatch axis2"></span>axis <span class="math">n₂</span></li>
        <li data-key="parallel" hidden><span class="swatch scaled"></span><span class="math">v∥</span> (not turned)</li>
        <li data-key="perpendicular" hidden><span class="swatch mid"></span><span class="math">v⊥</span>, turned <span class="math">θ/2</span> by q</li>
        <li data-key="secondHalf" hidden><span class="swatch second-half"></span>… and <span class="math">θ/2</span> more by q⁻¹</li>
        <li data-key="columns" hidden>col 1, 2, 3 of <span class="math">M</span>: <span class="math">q eₓ q⁻¹, q e<sub>y</sub> q⁻¹, q e<sub>z</sub> q⁻¹</span></li>
      </ul>
      <p class="hint">Drag, or focus the view and use the arrow keys, to turn it; wheel or + and − to zoom.</p>
    </figcaption>
  </figure>
  <section class="derivation" part="derivation" aria-label="derivation of r = q p q⁻¹">
    <p class="mode-back" hidden><button type="button" class="mode-link" data-mode-back>Back to all steps</button></p>
    <ol class="steps" part="steps"></ol>
  </section>
</div>`;
