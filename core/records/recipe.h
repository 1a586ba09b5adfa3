// Versioned inspection recipes: everything that makes tomorrow's scan of a part number behave like today's
// (CAD, pose, plan parameters, camera / strobe / depth settings, detection thresholds, the verdict rule).
// One JSON file per part number, "format": "specscan-recipe". See docs/records.md for the file format.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/inspection/defect_detector.h"
#include "core/planning/scan_plan.h"

namespace specscan::core {

/// The file format this build reads and writes ("format_version"). Newer files are rejected.
constexpr int kRecipeFormatVersion = 1;

/// The CAD model the recipe is for.
struct RecipeCad {
  std::string reference;  ///< a file path (relative paths are relative to the recipe file) or "demo:NAME"
  /// SHA-256 hex of the CAD content (cadContentHash()); empty = not checked.
  std::string sha256;
  std::string units =
      "mm";  ///< "mm", "m", "in" (parseLengthUnit()): unit of unit-less formats (STL, OBJ, PLY, OFF)
};

/// Where the part is expected on the table (table frame, m / rad); localisation refines it.
struct RecipePose {
  double xM = 0.0;
  double yM = 0.0;
  double yawRad = 0.0;
};

/// Line-scan camera settings.
struct RecipeCamera {
  double exposureS = 20e-6;           ///< (0, 0.1]
  std::string pixelFormat = "Mono8";  ///< "Mono8", "Mono12", "Mono16"
  double gainDb = 0.0;                ///< [0, 48]
};

/// Strobe (Gardasoft) settings.
struct RecipeStrobe {
  std::string mode = "continuous";   ///< "continuous" or "pulse"
  double brightnessPercent = 100.0;  ///< [0, 100]
  double pulseWidthS = 10e-6;        ///< pulse mode: (0, 0.01]
};

/// Depth camera settings used to localise the part.
struct RecipeDepth {
  bool enabled = true;      ///< false: the nominal pose is used as is
  int framesToAverage = 5;  ///< [1, 100]
  double minDepthM = 0.2;   ///< valid range (0 < min < max <= 10)
  double maxDepthM = 1.5;
};

/// When a part passes: a defect counts when its size is >= minSizeMm and its score >= minScore; the part
/// fails when a class has more counted defects than its maximum (classes missing from the map: `maxDefects`;
/// -1 = unlimited).
struct VerdictRule {
  double minSizeMm = 0.0;                         ///< >= 0
  double minScore = 0.0;                          ///< [0, 1]
  int maxDefects = 0;                             ///< default per class, >= -1
  std::map<std::string, int> maxDefectsPerClass;  ///< by defectClassName(); each >= -1
};

/// A recipe as held in memory. PlanParams and DetectorParams are the planner's and detector's own structs, so
/// a loaded recipe drives them directly. Fields of PlanParams not in the file (see docs/records.md) keep
/// their defaults.
struct Recipe {
  int formatVersion = kRecipeFormatVersion;
  int version = 0;         ///< bumped by saveRecipe(); 0 = never saved
  std::string partNumber;  ///< non-empty; the ProductId runs are filed under
  std::string description;
  RecipeCad cad;
  RecipePose nominalPose;
  PlanParams plan;
  RecipeCamera camera;
  RecipeStrobe strobe;
  RecipeDepth depth;
  DetectorParams detection;
  VerdictRule verdict;
  std::string
      cellFile;  ///< the cell description file (path, relative to the recipe file allowed); may be empty
};

/// A parsed recipe and the unknown keys found ("recipe: unknown key plan.gama_deg (ignored)").
struct LoadedRecipe {
  Recipe recipe;
  std::vector<std::string> warnings;
};

/// Parses and validates recipe JSON. Every field is checked; the first bad one is named in a kInvalidArgument
/// ("recipe: plan.gamma_deg must be in (0, 90), got 120"); malformed JSON or a wrong "format" is
/// kCorruptData; a newer format_version is kUnsupportedFormat. `source` names the file in messages.
Result<LoadedRecipe> parseRecipe(const std::string& json, const std::string& source = "recipe");
/// Reads and parses a recipe file (kNotFound / kUnreadable naming the path).
Result<LoadedRecipe> loadRecipe(const std::string& path);

/// Checks every field of an in-memory recipe; kInvalidArgument naming the first bad one (same names as the
/// file).
Result<void> validateRecipe(const Recipe& recipe);

/// The recipe as pretty JSON (keys sorted, 2-space indent), the exact file content saveRecipe() writes.
std::string recipeToJson(const Recipe& recipe);

/// SHA-256 hex of the canonical compact JSON of the recipe WITHOUT its "version" field: two saves of the
/// same content give the same hash, any change of content gives a different one.
std::string recipeContentHash(const Recipe& recipe);
/// SHA-256 hex of what a scan plan depends on (CAD reference + hash + units, plan parameters): a stored plan
/// whose hash differs is stale.
std::string recipePlanHash(const Recipe& recipe);

/// Saves atomically (writeFileAtomically) with version = max(recipe.version, version of the file already at
/// `path`) + 1; updates recipe.version and returns it. Validates first (nothing written on error).
Result<int> saveRecipe(Recipe& recipe, const std::string& path);

/// Content hash of a CAD reference: SHA-256 of the file bytes; for "demo:NAME" the SHA-256 of the generated
/// mesh (vertex coordinates as little-endian doubles, then triangle indices as little-endian int32), so a
/// change of the generator shows. `baseDir` resolves relative paths (empty = current directory).
Result<std::string> cadContentHash(const std::string& reference, const std::string& baseDir = {});

/// One defect as the verdict rule sees it.
struct VerdictDefect {
  std::string defectClass;  ///< defectClassName()
  double sizeMm = 0.0;
  double score = 0.0;
};
/// Whether one defect counts against the part under the rule (size and score thresholds).
bool defectCounts(const VerdictRule& rule, const VerdictDefect& defect);
/// True when the part passes the rule.
bool partPasses(const VerdictRule& rule, const std::vector<VerdictDefect>& defects);

}  // namespace specscan::core
