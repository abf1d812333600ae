#!/usr/bin/env node
// Validates glTF/GLB files with the Khronos glTF validator (npm package
// gltf-validator, which has a JavaScript API and no command line).
// Usage: node tests/gltf_validate.js FILE...  Prints one line per file
// ("FILE: N errors, M warnings" plus the messages) and exits 1 when any file
// has an error, 2 on usage or I/O failure. A GLB with EXT_meshopt_compression
// is validated twice: as written (the validator checks the extension's JSON
// but reads no compressed data) and with its buffers decoded by meshopt's
// reference decoder (tests/meshopt_unpack.mjs, line "FILE (meshopt decoded)"),
// so its accessors are checked against the data they describe.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function validate(file, bytes, label) {
  const dir = path.dirname(file);
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(dir, decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const issues = report.issues;
  console.log(`${label}: ${issues.numErrors} errors, ${issues.numWarnings} warnings`);
  for (const m of issues.messages) {
    if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
  }
  return issues.numErrors;
}

async function main() {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: node gltf_validate.js FILE...');
    process.exit(2);
  }
  let errors = 0;
  for (const f of files) {
    try {
      const bytes = new Uint8Array(fs.readFileSync(f));
      errors += await validate(f, bytes, f);
      if (f.endsWith('.glb')) {
        const { usesMeshopt, unpackMeshopt } = await import('./meshopt_unpack.mjs');
        if (usesMeshopt(bytes)) {
          errors += await validate(f, await unpackMeshopt(bytes), `${f} (meshopt decoded)`);
        }
      }
    } catch (e) {
      console.error(`${f}: ${e}`);
      process.exit(2);
    }
  }
  process.exit(errors > 0 ? 1 : 0);
}
main();
