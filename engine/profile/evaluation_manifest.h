#pragma once
// What an evaluation's output directory holds: the scene (its canonical path and a hash of its
// bytes) and every option that changes the results, written beside results.json once it is
// complete. `specula report` reuses the results of `specula evaluate` (or of an earlier report)
// when the manifest it would write equals the one on disk (docs/commands/report.md).
#include <filesystem>
#include <string>

#include "profile/probe_evaluation.h"

namespace specula::profile {

// The manifest's file name inside an evaluation's output directory.
inline constexpr const char* kManifestName = "evaluation-manifest.json";

// The manifest of evaluating `options` (the scene file's bytes are read and hashed), as JSON text.
// The thread count is left out: it changes only how fast the results come. InputError naming the
// scene when it cannot be read.
std::string evaluation_manifest(const EvaluationOptions& options);

// Whether `dir` holds a manifest equal to `manifest` (compared as JSON values, so formatting does
// not matter). A missing or unreadable manifest is not an error: it just does not match.
bool manifest_matches(const std::filesystem::path& dir, const std::string& manifest);

// Writes `manifest` as DIR/evaluation-manifest.json, atomically; call after every result file is
// complete. remove_manifest before rewriting any of them, so a run stopped half way never leaves
// an old manifest describing new files.
void write_manifest(const std::filesystem::path& dir, const std::string& manifest);
void remove_manifest(const std::filesystem::path& dir);

}  // namespace specula::profile
