// specscan-cli scan: a complete inspection on the simulated cell, recorded in the records database.
#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <string>
#include <vector>

namespace specscan::app {

/// `specscan-cli scan --recipe FILE | --part MESH --serial S [--sim] [--defects FILE | --random-defects N]
/// [--seed N] [--db PATH] [--max-patches N] [--no-localise] [--place X,Y,YAW] [--inject FAULT]... [--json]
/// [--bench] [--verbose]`; returns the process exit code: 0 pass, 1 fail (defects found), 2 error (reason
/// on stderr).
int runScan(const QStringList& arguments);

/// The default records database: $XDG_DATA_HOME/specscan/records.db, or ~/.local/share/specscan/records.db.
QString defaultRecordsDb();

/// What a scan needs beyond the recipe, stored with the run (RunInfo::deviceSerialsJson, key "sim") so that
/// `resume` rebuilds the same simulated cell.
struct SimScanSetup {
  std::string defectsJson;  ///< specscan-defects document
  unsigned long long seed = 1;
  int maxPatches = 0;
  std::string cellJson;  ///< the cell description used
  bool localise = true;  ///< localise the part with the depth camera (false: the cell's nominal pose)
  /// Where the simulated part really lies, relative to the cell's nominal pose in the table plane: metres,
  /// radians about the table normal (offsetPartPose()). All zero = at the nominal pose.
  double placeXM = 0, placeYM = 0, placeYawRad = 0;
  std::string imageFormat = "png";  ///< "png" or "pgm"
  int frameLines = 256;             ///< longest camera frame (ScanRunConfig::frameLines)
  bool skipUnreachable = true;      ///< ScanRunConfig::skipUnreachable (false: --unreachable fail)
  /// Pacing of the simulator only (not stored with the run; resume uses the defaults).
  double robotTimeScale = 50;    ///< SimCellOptions::robotTimeScale
  bool robotFastForward = true;  ///< SimCellOptions::robotFastForward (false: --robot-paced)
  std::string operatorName;      ///< who started the run (RunInfo::operatorName)
};

/// The stored form of a setup (RunInfo::deviceSerialsJson, key "sim"), without the pacing fields.
QJsonObject simSetupToJson(const SimScanSetup& setup);
/// The setup stored by simSetupToJson, with the run's cell description; a key missing from an older run
/// keeps SimScanSetup's default.
SimScanSetup simSetupFromJson(const QJsonObject& sim, const QJsonObject& cell);

/// How executeSimScan prints: --json (one JSON object), --bench (the JSON object with the timing breakdown
/// only), --verbose (text with the timing breakdown).
struct ScanOutput {
  bool json = false;
  bool bench = false;
  bool verbose = false;
};

/// Runs (or, with a non-empty resumeResultId, resumes) a simulated scan and prints the summary; exit code as
/// runScan(). `injects` are test-only faults ("protective-stop@patch3", ...).
int executeSimScan(const std::string& recipeJson, const SimScanSetup& setup, const std::string& serial,
                   const QString& dbPath, const std::string& resumeResultId, const QStringList& injects,
                   const ScanOutput& output);

}  // namespace specscan::app
