// libFuzzer target: the RTDE stream parser and every payload decoder (devices/ur/rtde_protocol.h) on
// arbitrary bytes. The first byte picks how the input is cut into chunks, so chunk boundaries are fuzzed as
// well.
#include <cstddef>
#include <cstdint>
#include <string>

#include "devices/ur/rtde_protocol.h"

namespace ur = specscan::devices::ur;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 16;
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  ur::RtdeRecipe recipe;
  recipe.id = 1;
  recipe.names = {"timestamp",
                  "actual_q",
                  "robot_mode",
                  "runtime_state",
                  "safety_status_bits",
                  "payload_cog",
                  "joint_mode",
                  "actual_digital_input_bits",
                  "output_bit_register_64"};
  recipe.types = {ur::RtdeType::kDouble,       ur::RtdeType::kVector6d,      ur::RtdeType::kInt32,
                  ur::RtdeType::kUint32,       ur::RtdeType::kVector6Uint32, ur::RtdeType::kVector3d,
                  ur::RtdeType::kVector6Int32, ur::RtdeType::kUint64,        ur::RtdeType::kBool};
  ur::RtdeStreamParser parser;
  for (std::size_t pos = 0; pos < bytes.size(); pos += chunk) {
    parser.feed(bytes.data() + pos, std::min(chunk, bytes.size() - pos));
    for (;;) {
      auto next = parser.next();
      if (!next || !next->has_value()) break;
      const std::string& p = (*next)->payload;
      for (int version = 1; version <= 2; ++version) {
        (void)ur::decodeDataPackage(version, p, recipe);
        (void)ur::decodeTextMessage(version, p);
        (void)ur::decodeSetupOutputsReply(version, p, recipe.names);
        (void)ur::decodeSetupOutputsRequest(version, p);
      }
      (void)ur::decodeSetupInputsReply(p, recipe.names);
      (void)ur::decodeSetupInputsRequest(p);
      (void)ur::decodeProtocolVersionReply(p);
      (void)ur::decodeProtocolVersionRequest(p);
      (void)ur::decodeAcceptedReply(p);
      (void)ur::decodeUrControlVersionReply(p);
      (void)ur::hexBytes(p);
    }
    if (parser.failed()) break;
  }
  (void)parser.finish();
  return 0;
}
