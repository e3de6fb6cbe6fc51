// node validate_manifest.js SCHEMA MANIFEST...: validates each manifest against the JSON Schema
// (draft 2020-12) with ajv; exits 1 listing the errors. `--probe` exits 0 when ajv is installed
// (npm ci in this directory), so the C++ test can tell "not installed" from "invalid".
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
let Ajv2020;
try {
  Ajv2020 = require("ajv/dist/2020").default;
} catch (e) {
  console.error("ajv is not installed here: run `npm ci` in " + new URL(".", import.meta.url).pathname);
  process.exit(2);
}
const args = process.argv.slice(2);
if (args[0] === "--probe") process.exit(0);
if (args.length < 2) {
  console.error("usage: node validate_manifest.js SCHEMA MANIFEST...");
  process.exit(2);
}
const ajv = new Ajv2020({ allErrors: true, strict: true, strictRequired: false, allowUnionTypes: true });
const validate = ajv.compile(JSON.parse(readFileSync(args[0], "utf8")));
let failed = false;
for (const file of args.slice(1)) {
  if (validate(JSON.parse(readFileSync(file, "utf8")))) {
    console.log(file + ": valid");
    continue;
  }
  failed = true;
  for (const e of validate.errors) console.error(`${file}: error: ${e.instancePath || "/"}: ${e.message}`);
}
process.exit(failed ? 1 : 0);
