// Runs the Khronos glTF-Validator on every .gltf/.glb below a directory and writes one trimmed JSON
// report per file, named after the file's relative path plus ".json". The C++ tests compare
// `specula info` against these reports, so the validator stays an independent oracle without the
// tests needing node. Usage (see README.md):
//   node validate.mjs /usr/share/assimp/models/glTF2 ../../tests/data/gltf-validator
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

// Error messages kept per issue code: enough to see where a file is broken, while a file with
// thousands of out-of-range indices still gives a report of a few kilobytes.
const kMaxMessagesPerCode = 8;
// The validator's severity for errors (1 warning, 2 info, 3 hint).
const kSeverityError = 0;
// The `info` fields the importer is compared against, plus a few that explain a file.
const kInfoFields = [
  'version', 'generator', 'extensionsUsed', 'extensionsRequired', 'animationCount', 'materialCount',
  'hasMorphTargets', 'hasSkins', 'hasTextures', 'hasDefaultScene', 'drawCallCount',
  'totalVertexCount', 'totalTriangleCount', 'maxUVs', 'maxInfluences', 'maxAttributes',
];

function findModels(root) {
  const found = [];
  for (const entry of fs.readdirSync(root, { withFileTypes: true })) {
    const full = path.join(root, entry.name);
    if (entry.isDirectory()) found.push(...findModels(full));
    else if (/\.(gltf|glb)$/i.test(entry.name)) found.push(full);
  }
  return found.sort();
}

function trimReport(report, relative, root) {
  // Messages of IO errors quote absolute paths; keep the reports independent of the machine.
  const portable = (text) => text.split(path.resolve(root) + path.sep).join('');
  const errors = report.issues.messages.filter((m) => m.severity === kSeverityError);
  const errorCounts = {};
  const kept = [];
  for (const m of errors) {
    errorCounts[m.code] = (errorCounts[m.code] ?? 0) + 1;
    if (errorCounts[m.code] <= kMaxMessagesPerCode) {
      kept.push({ code: m.code, pointer: m.pointer ?? null, message: portable(m.message) });
    }
  }
  const info = {};
  for (const field of kInfoFields) {
    if (report.info && field in report.info) info[field] = report.info[field];
  }
  return {
    file: relative,
    validatorVersion: report.validatorVersion,
    mimeType: report.mimeType,
    issues: {
      numErrors: report.issues.numErrors,
      numWarnings: report.issues.numWarnings,
      errorCounts,
      errors: kept,
    },
    info,
  };
}

async function validateOne(file, relative, root) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: relative,
    maxIssues: 0,
    writeTimestamp: false,
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      const resource = path.resolve(path.dirname(file), decodeURIComponent(uri));
      fs.readFile(resource, (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
    }),
  });
  return trimReport(report, relative, root);
}

async function main() {
  const [root, outDir] = process.argv.slice(2);
  if (!root || !outDir) {
    console.error('usage: node validate.mjs MODEL_DIR REPORT_DIR');
    process.exit(2);
  }
  let failures = 0;
  for (const file of findModels(root)) {
    const relative = path.relative(root, file).split(path.sep).join('/');
    const outFile = path.join(outDir, `${relative}.json`);
    try {
      const report = await validateOne(file, relative, root);
      fs.mkdirSync(path.dirname(outFile), { recursive: true });
      fs.writeFileSync(outFile, `${JSON.stringify(report, null, 2)}\n`);
      console.log(`${relative}: ${report.issues.numErrors} errors`);
    } catch (error) {
      // The validator rejects only when it cannot even detect the format; record nothing then.
      console.error(`${relative}: validator failed: ${error}`);
      failures += 1;
    }
  }
  process.exit(failures === 0 ? 0 : 1);
}

await main();
