// Translated text for core error codes (the core's own messages are English and go into details).
#pragma once

#include <QString>

#include "core/common/result.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// One translated sentence that tells the user what kind of failure `code` is. Thread-safe (tr() is).
QString errorCodeText(core::ErrorCode code);

/// Error::toString() as a QString (UTF-8), untranslated: the technical details.
QString errorDetails(const core::Error& error);

}  // namespace ui
}  // namespace specscan
