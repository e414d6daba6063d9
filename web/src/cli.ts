#!/usr/bin/env node
// The `quatlab` command (package.json "bin"): `npx quatlab scorm PAGE.html --out FILE.zip …`.
import { SCORM_USAGE, runScorm } from './scorm/command.js';

const [command, ...args] = process.argv.slice(2);
if (command === 'scorm') process.exitCode = runScorm(args);
else {
  console.error(command && command !== '--help' && command !== '-h' ? `quatlab: unknown command ${command}\n\n${SCORM_USAGE}` : SCORM_USAGE);
  process.exitCode = command === '--help' || command === '-h' ? 0 : 1;
}
