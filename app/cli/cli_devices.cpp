#include "app/cli/cli_devices.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSerialPortInfo>
#include <chrono>
#include <cstdio>
#include <memory>

#include "app/cli/cli_common.h"
#include "core/cell/cell_description.h"
#include "devices/linescan/aravis_line_camera.h"
#include "devices/linescan/device_factory.h"

namespace specscan::app {

namespace {

using core::CellDeviceRole;

constexpr CellDeviceRole kRoles[] = {CellDeviceRole::kRobot, CellDeviceRole::kLineCamera,
                                     CellDeviceRole::kStrobe, CellDeviceRole::kDepthCamera};

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

struct ProbeResult {
  bool ok = false;
  std::string state;
  std::string error;
  std::string nextStep;
  std::string detail;  ///< what the probe saw beyond the connection (a depth camera's first frame)
  double seconds = 0;
};

// Builds one role's device from the cell and connects it; never throws, each role on its own.
ProbeResult probe(const core::CellDescription& cell, CellDeviceRole role) {
  ProbeResult r;
  const auto t0 = std::chrono::steady_clock::now();
  std::shared_ptr<devices::Device> device;
  std::shared_ptr<devices::DepthCamera> depth;  // set for the depth camera: the probe also takes a frame
  core::Result<void> built = core::Result<void>();
  switch (role) {
    case CellDeviceRole::kRobot: {
      auto d = devices::makeRobot(cell);
      if (d)
        device = *d;
      else
        built = d.error();
      break;
    }
    case CellDeviceRole::kLineCamera: {
      auto d = devices::makeLineCamera(cell, {}, nullptr);
      if (d)
        device = *d;
      else
        built = d.error();
      break;
    }
    case CellDeviceRole::kStrobe: {
      auto d = devices::makeStrobe(cell);
      if (d)
        device = *d;
      else
        built = d.error();
      break;
    }
    case CellDeviceRole::kDepthCamera: {
      auto d = devices::makeDepthCamera(cell, {});
      if (d) {
        device = *d;
        depth = *d;
      } else
        built = d.error();
      break;
    }
  }
  if (!built) {
    r.state = "not_built";
    r.error = built.error().toString();
  } else {
    auto ok = device->connect();
    const devices::DeviceStatus st = device->status();
    r.state = devices::connectionStateName(st.state);
    r.ok = static_cast<bool>(ok);
    if (!ok) {
      r.error = ok.error().toString();
      r.nextStep = st.nextStep;
    } else if (depth) {
      // A recording or sensor that opens but yields no frame (wrong intrinsics, unreadable files, no stream)
      // would only show at the first scan: take one frame now.
      auto frame = depth->capture(cell.devices.depthCamera.timeout("frame", 2.0));
      if (frame) {
        r.detail = "frame " + std::to_string(frame->width) + " x " + std::to_string(frame->height);
      } else {
        r.ok = false;
        r.error = core::Error(frame.error()).withContext("taking a probe frame").toString();
      }
    }
    device->disconnect();
  }
  r.seconds = secondsSince(t0);
  return r;
}

}  // namespace

int runDevices(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "List the GigE Vision cameras and serial ports this PC sees; with --cell, the cell's configured "
      "devices, "
      "and with --probe whether each one answers.");
  parser.addHelpOption();
  parser.addOption({"cell", "Cell file whose \"devices\" section to show.", "FILE"});
  parser.addOption({"probe", "Connect to each configured device and report ok or the reason it failed."});
  parser.addOption({"no-discovery", "Skip the GigE Vision camera discovery."});
  parser.addOption({"json", "Print one JSON object instead of text."});
  if (!parser.parse(QStringList{"specscan-cli devices"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  if (!parser.positionalArguments().isEmpty())
    return reportUsageError("devices takes no positional arguments (see --help)");
  if (parser.isSet("probe") && !parser.isSet("cell")) return reportUsageError("--probe needs --cell FILE");
  const bool json = parser.isSet("json");

  core::CellDescription cell;
  std::vector<std::string> warnings;
  const bool haveCell = parser.isSet("cell");
  if (haveCell) {
    auto loaded = core::loadCellDescription(parser.value("cell").toStdString(), &warnings);
    if (!loaded) return reportError(loaded.error());
    cell = *loaded;
  }
  for (const std::string& w : warnings) std::fprintf(stderr, "specscan-cli: warning: %s\n", w.c_str());

  QJsonObject out;
  QString text;
  // GigE Vision cameras.
  if (!parser.isSet("no-discovery")) {
    const std::vector<devices::GigeCameraInfo> cams = devices::discoverGigeCameras();
    QJsonArray arr;
    text += QString("GigE Vision cameras: %1\n").arg(cams.size());
    for (const devices::GigeCameraInfo& c : cams) {
      arr.append(QJsonObject{{"id", q(c.id)},
                             {"vendor", q(c.vendor)},
                             {"model", q(c.model)},
                             {"serial", q(c.serial)},
                             {"address", q(c.address)},
                             {"protocol", q(c.protocol)}});
      text += QString("  %1  vendor %2  model %3  serial %4  address %5\n")
                  .arg(q(c.id), q(c.vendor), q(c.model), q(c.serial), q(c.address));
    }
    out["gige_cameras"] = arr;
  }
  // Serial ports.
  {
    const QList<QSerialPortInfo> ports = QSerialPortInfo::availablePorts();
    QJsonArray arr;
    text += QString("Serial ports: %1\n").arg(ports.size());
    for (const QSerialPortInfo& p : ports) {
      arr.append(QJsonObject{{"path", p.systemLocation()},
                             {"description", p.description()},
                             {"manufacturer", p.manufacturer()},
                             {"serial", p.serialNumber()}});
      text += QString("  %1  %2%3\n")
                  .arg(p.systemLocation(), p.description(),
                       p.manufacturer().isEmpty() ? QString() : "  (" + p.manufacturer() + ")");
    }
    out["serial_ports"] = arr;
  }
  int failed = 0;
  if (haveCell) {
    out["cell"] = parser.value("cell");
    QJsonArray arr;
    text += QString("Cell %1 devices:\n").arg(parser.value("cell"));
    for (CellDeviceRole role : kRoles) {
      const core::CellDeviceConfig& d = cell.devices[role];
      const bool available = devices::isDriverAvailable(role, d.driver);
      QJsonObject o{{"role", core::cellDeviceRoleKey(role)},
                    {"driver", q(d.driver)},
                    {"name", q(d.name)},
                    {"address", q(d.address)},
                    {"available", available}};
      QString line = QString("  %1  driver %2").arg(core::cellDeviceRoleKey(role), -13).arg(q(d.driver));
      if (!d.address.empty()) line += "  address " + q(d.address);
      if (!available) line += "  (not available in this build)";
      if (parser.isSet("probe")) {
        const ProbeResult r = probe(cell, role);
        if (!r.ok) ++failed;
        QJsonObject p{{"ok", r.ok}, {"state", q(r.state)}, {"seconds", r.seconds}};
        if (!r.detail.empty()) p["detail"] = q(r.detail);
        if (!r.ok) {
          p["error"] = q(r.error);
          if (!r.nextStep.empty()) p["next_step"] = q(r.nextStep);
        }
        o["probe"] = p;
        line += r.ok ? QString("  ok (%1 s%2)")
                           .arg(r.seconds, 0, 'f', 2)
                           .arg(r.detail.empty() ? QString() : ", " + q(r.detail))
                     : "  ERROR: " + q(r.error);
        if (!r.ok && !r.nextStep.empty()) line += " -> " + q(r.nextStep);
      }
      text += line + "\n";
      arr.append(o);
    }
    out["devices"] = arr;
    if (parser.isSet("probe")) out["probe_failures"] = failed;
  }
  if (json) {
    std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Compact).constData());
  } else {
    std::fputs(text.toLocal8Bit().constData(), stdout);
  }
  std::fflush(stdout);
  return failed > 0 ? kExitFail : kExitOk;
}

}  // namespace specscan::app
