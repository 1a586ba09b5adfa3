// Shared pieces of specscan-cli's subcommands: exit codes, error printing, common options.
#pragma once

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <chrono>

#include "core/common/result.h"
#include "core/mesh/mesh_loader.h"

namespace specscan::app {

/// Process exit codes of specscan-cli (documented in the user guide).
enum ExitCode : int { kExitOk = 0, kExitFail = 1, kExitError = 2 };

/// Prints "specscan-cli: error: <reason>" as one line on stderr and returns kExitError.
int reportError(const core::Error& error);
int reportUsageError(const QString& message);

/// Prints one compact JSON object as a line on stdout and flushes (benchmarks print JSON lines).
void printJsonLine(const QJsonObject& object);

/// Seconds since `start` on the steady clock.
double secondsSince(std::chrono::steady_clock::time_point start);

/// Adds --units, --max-triangles, --chordal-tolerance, --angular-tolerance to a parser.
void addMeshLoadOptions(QCommandLineParser& parser);
/// Reads them back; an Error for a bad value naming the option.
core::Result<core::MeshLoadOptions> meshLoadOptions(const QCommandLineParser& parser);

}  // namespace specscan::app
