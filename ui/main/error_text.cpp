#include "ui/main/error_text.h"

#include <QCoreApplication>

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

QString errorCodeText(core::ErrorCode code) {
  using core::ErrorCode;
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return QCoreApplication::translate("specscan::ui::Error", "A parameter is out of its valid range.");
    case ErrorCode::kNotFound:
      return QCoreApplication::translate("specscan::ui::Error", "The file or part does not exist.");
    case ErrorCode::kUnreadable:
      return QCoreApplication::translate("specscan::ui::Error", "The file exists but cannot be read.");
    case ErrorCode::kUnsupportedFormat:
      return QCoreApplication::translate("specscan::ui::Error", "SpecScan cannot read this file type.");
    case ErrorCode::kCorruptData:
      return QCoreApplication::translate("specscan::ui::Error",
                                         "The file is damaged or not what its name says.");
    case ErrorCode::kEmpty:
      return QCoreApplication::translate("specscan::ui::Error", "The file contains no usable geometry.");
    case ErrorCode::kLimitExceeded:
      return QCoreApplication::translate("specscan::ui::Error",
                                         "The part is larger than the configured limit.");
    case ErrorCode::kCancelled:
      return QCoreApplication::translate("specscan::ui::Error", "Cancelled.");
    case ErrorCode::kIoError:
      return QCoreApplication::translate("specscan::ui::Error",
                                         "Reading or writing failed at the system level.");
    case ErrorCode::kDeviceError:
      return QCoreApplication::translate("specscan::ui::Error", "A device reported a fault.");
    case ErrorCode::kTimeout:
      return QCoreApplication::translate("specscan::ui::Error", "The operation timed out.");
    case ErrorCode::kPermissionDenied:
      return QCoreApplication::translate("specscan::ui::Error", "Your role does not allow this action.");
    case ErrorCode::kInternal:
      break;
  }
  return QCoreApplication::translate("specscan::ui::Error", "An internal error occurred.");
}

QString errorDetails(const core::Error& error) {
  return QString::fromStdString(error.toString());
}

}  // namespace ui
}  // namespace specscan
