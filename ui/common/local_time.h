// Stored times (UTC, ISO 8601) as the operator reads them: local time in the locale's format. One definition
// for every page that shows a run, a review row or an account.
#pragma once

#include <QDateTime>
#include <QString>
#include <string>

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {".
namespace specscan {
namespace ui {

/// A stored UTC time ("2026-12-13T09:40:16.123Z"; a time without a zone is taken as UTC) as local time;
/// invalid when it does not parse.
QDateTime localFromUtcIso(const std::string& utcIso);

/// localFromUtcIso() in the locale's short format; the stored text unchanged when it does not parse, empty
/// for an empty time.
QString localTimeText(const std::string& utcIso);

}  // namespace ui
}  // namespace specscan
