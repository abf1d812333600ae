// Promises over ergc_worker.js: decode .erg bytes in a Web Worker.
//
//   import { ErgcWorkerDecoder } from './ergc_worker_client.js';
//   const d = new ErgcWorkerDecoder();          // or new ErgcWorkerDecoder(workerUrl)
//   const r = await d.decode(uint8array, 'f.erg');
//   // r: what ergc.decode returns (web/ergc_decoder.js)
//
// A refused sketch rejects with an ErgcWorkerError whose message is the
// CLI's line and whose exitCode (also `code`) its exit code. The bytes are
// copied to the worker; the caller keeps them. terminate() stops the worker
// and rejects what is still pending.

export class ErgcWorkerError extends Error {
  constructor(message, exitCode) {
    super(message);
    this.name = 'ErgcWorkerError';
    this.exitCode = exitCode;
    this.code = exitCode; // as ErgcError names it
  }
}

export class ErgcWorkerDecoder {
  constructor(url = new URL('./ergc_worker.js', import.meta.url)) {
    this._worker = new Worker(url, { type: 'module' });
    this._pending = new Map();
    this._nextId = 1;
    this._worker.onmessage = (event) => {
      const { id, result, error } = event.data;
      const request = this._pending.get(id);
      if (request === undefined) return;
      this._pending.delete(id);
      if (error !== undefined) request.reject(new ErgcWorkerError(error.message, error.exitCode));
      else request.resolve(result);
    };
    // A worker script that fails to load or throws at the top level.
    this._worker.onerror = (event) => {
      event.preventDefault();
      this._failAll(`ergc worker: ${event.message || 'failed to start'} (${url})`);
    };
  }

  decode(bytes, name = 'sketch.erg') {
    if (!(bytes instanceof Uint8Array)) {
      return Promise.reject(new TypeError('decode needs a Uint8Array of .erg bytes'));
    }
    if (this._worker === null) return Promise.reject(new Error('ergc worker: terminated'));
    const id = this._nextId++;
    return new Promise((resolve, reject) => {
      this._pending.set(id, { resolve, reject });
      this._worker.postMessage({ id, bytes, name });
    });
  }

  terminate() {
    if (this._worker === null) return;
    this._worker.terminate();
    this._worker = null;
    this._failAll('ergc worker: terminated');
  }

  _failAll(message) {
    for (const { reject } of this._pending.values()) reject(new ErgcWorkerError(message, 1));
    this._pending.clear();
  }
}
