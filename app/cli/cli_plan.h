// `specscan-cli plan MESH`: the paper's planning pipeline from the command line.
#pragma once

#include <QCommandLineParser>
#include <QStringList>

namespace specscan::app {

/// Runs the subcommand (arguments after "plan"); prints the summary or one JSON object; returns the exit
/// code.
int runPlan(const QStringList& arguments);

/// Adds the planning options (gamma, beta, samples, strategy, optics, ...) to a parser.
void addPlanOptions(QCommandLineParser& parser);

}  // namespace specscan::app
