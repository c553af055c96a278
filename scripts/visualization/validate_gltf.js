#!/usr/bin/env node
// Validates glTF 2.0 files with the Khronos glTF validator (npm gltf-validator, installed by the
// project's package.json): node validate_gltf.js FILE.glb...
// Prints one line per file (errors, warnings, infos; the error messages), exits 1 if any file has
// an error, 77 if the validator is not installed (a visible skip for the tests).
'use strict';
const fs = require('fs');
const path = require('path');
let validator;
try {
  validator = require(path.join(__dirname, '..', '..', 'node_modules', 'gltf-validator'));
} catch (e) {
  console.log('SKIPPED: gltf-validator is not installed (npm ci in the repository root)');
  process.exit(77);
}
async function main() {
  const files = process.argv.slice(2);
  let failed = 0;
  for (const f of files) {
    const bytes = new Uint8Array(fs.readFileSync(f));
    try {
      const report = await validator.validateBytes(bytes, { uri: path.basename(f), maxIssues: 50 });
      const i = report.issues;
      console.log(`${f}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
      for (const m of i.messages)
        if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code}: ${m.message} (${m.pointer || ''})`);
      if (i.numErrors > 0) failed++;
    } catch (e) {
      console.log(`${f}: the validator failed: ${e}`);
      failed++;
    }
  }
  process.exit(failed ? 1 : 0);
}
main();
