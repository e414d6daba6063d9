// The shadow DOM of <quatlab-exercise>: its parts (the `part` names the reference lists) and the
// elements the class finds by selector.
export const TEMPLATE = `
<div class="exercise" part="exercise">
  <header>
    <h3 part="title"></h3>
    <span class="meta" part="meta"></span>
  </header>
  <p class="alert" role="alert" part="alert"></p>
  <p class="question" part="question"></p>
  <div class="given" part="given"></div>
  <form novalidate part="form">
    <div class="parts"></div>
    <div class="actions">
      <button type="submit" class="primary" part="check">Check</button>
      <button type="button" class="hint" part="hint-button">Hint</button>
      <button type="button" class="show" part="solution-button" aria-expanded="false">Show solution</button>
      <button type="button" class="new" part="new-button">New problem</button>
    </div>
  </form>
  <p class="feedback" role="status" aria-live="polite" part="feedback"></p>
  <ol class="hints" aria-label="hints" part="hints"></ol>
  <section class="solution" part="solution" hidden>
    <h4>Worked solution</h4>
    <ol class="steps" part="steps"></ol>
  </section>
</div>`;
