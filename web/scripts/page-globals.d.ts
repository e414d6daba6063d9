// What the measuring scripts' page functions (page.addInitScript, page.evaluate) keep on
// window between calls; they run in the browser, so this is all the checker sees of them.
export {};

declare global {
  interface Window {
    /** slerp-evidence.mjs: main-thread ms of requestAnimationFrame callbacks, by frame time. */
    __frameWork: Map<number, number>;
    /** slerp-evidence.mjs: total ms by callback name (the element's step, the renderer's flush). */
    __frameParts: Map<string, number>;
    /** hypersphere-evidence.mjs: main-thread ms of requestAnimationFrame callbacks, by frame time. */
    __frames: Map<number, number>;
    /** hypersphere-evidence.mjs: each frame's ms, by callback name. */
    __parts: Map<string, number[]>;
    /** first-frame.mjs, first-frame-work.mjs: performance.now() when the widget's canvas first had pixels. */
    firstFrame?: number;
  }
}
