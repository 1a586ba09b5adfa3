// `specscan-cli info MESH`: what is in a mesh file, as numbers a user can check.
#pragma once

#include <QStringList>

namespace specscan::app {

/// Runs the subcommand on its arguments (argv without the program and subcommand names).
/// Returns the process exit code; prints the report on stdout and errors on stderr.
int runInfo(const QStringList& arguments);

}  // namespace specscan::app
