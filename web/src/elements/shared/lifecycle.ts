// What every element does on connect and disconnect: wait for the core, then set up, once per
// connection. An element appended, removed and appended again in one tick is connected twice
// before the core's promise resolves; only the set-up of the connection still current may run,
// or it builds two scenes and the first one is never disposed.
import { init } from '../../index.js';

/** One element's connections: each connect() starts one, disconnect() ends it. */
export class Connection {
  #current = 0;

  /**
   * Loads the core, then calls `setUp` if this connection is still the current one (else
   * nothing: a later connect() has its own). `failed` is told why the core did not load.
   */
  connect(setUp: () => void, failed: (error: unknown) => void): void {
    const id = ++this.#current;
    init().then(
      () => id === this.#current && setUp(),
      (error: unknown) => id === this.#current && failed(error),
    );
  }

  /** Ends the current connection: a set-up still waiting for the core will not run. */
  disconnect(): void {
    this.#current++;
  }
}
