// libFuzzer target: every Dashboard reply parser (devices/ur/dashboard_protocol.h) on one arbitrary line.
#include <cstddef>
#include <cstdint>
#include <string>

#include "devices/ur/dashboard_protocol.h"

namespace ur = specscan::devices::ur;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  (void)ur::checkReply(line);
  (void)ur::parsePowerOnReply(line);
  (void)ur::parseBrakeReleaseReply(line);
  (void)ur::parsePlayReply(line);
  (void)ur::parseUnlockProtectiveStopReply(line);
  (void)ur::parseLoadReply(line);
  (void)ur::parseRobotModeReply(line);
  (void)ur::parseSafetyModeReply(line);
  (void)ur::parseSafetyStatusReply(line);
  (void)ur::parseRemoteControlReply(line);
  (void)ur::parseRunningReply(line);
  (void)ur::parseProgramStateReply(line);
  auto version = ur::parsePolyscopeVersionReply(line);
  if (version) {
    (void)ur::checkCommandSupported(ur::safetyStatusRequest(), *version);
    (void)ur::checkCommandSupported(ur::isInRemoteControlRequest(), *version);
  }
  (void)ur::loadRequest(line);
  (void)ur::quoteForMessage(line);
  return 0;
}
