#include "devices/ur/ur_control_script.h"

namespace specscan::devices::ur {

namespace {

/// Replaces every "{key}" in `text`.
std::string substitute(std::string text, const std::vector<std::pair<std::string, std::string>>& values) {
  for (const auto& [key, value] : values) {
    const std::string pattern = "{" + key + "}";
    for (std::size_t pos = text.find(pattern); pos != std::string::npos; pos = text.find(pattern, pos)) {
      text.replace(pos, pattern.size(), value);
      pos += value.size();
    }
  }
  return text;
}

// The program. Motion runs in its own thread so the main loop keeps reading registers while a move executes
// and can kill the move for a stop. Shared variables are globals (URScript threads only see globals); the
// critical sections keep the main loop and the motion thread from interleaving their register writes.
constexpr const char* kTemplate = R"(def {name}():
  global cmd_type = 0
  global cmd_target = [0, 0, 0, 0, 0, 0]
  global cmd_v = 0.1
  global cmd_a = 0.1
  global cmd_pending = False
  global last_id = read_input_integer_register({reg_id})
  write_output_integer_register({reg_accepted}, last_id)
  write_output_integer_register({reg_state}, {state_idle})
  write_output_integer_register({reg_token}, {token})
  thread motion_thread():
    while True:
      if cmd_pending:
        enter_critical
        cmd_pending = False
        exit_critical
        if cmd_type == {type_movej}:
          movej(cmd_target, a=cmd_a, v=cmd_v)
        elif cmd_type == {type_movel}:
          movel(p[cmd_target[0], cmd_target[1], cmd_target[2], cmd_target[3], cmd_target[4], cmd_target[5]], a=cmd_a, v=cmd_v)
        end
        enter_critical
        if not cmd_pending:
          write_output_integer_register({reg_state}, {state_done})
        end
        exit_critical
      end
      sync()
    end
  end
  global mover = run motion_thread()
  while True:
    id = read_input_integer_register({reg_id})
    if id != last_id:
      last_id = id
      typ = read_input_integer_register({reg_type})
      if typ == {type_stop}:
        kill mover
        if cmd_type == {type_movel}:
          stopl(read_input_float_register({reg_stop_tool}))
        else:
          stopj(read_input_float_register({reg_stop_joint}))
        end
        enter_critical
        cmd_pending = False
        write_output_integer_register({reg_accepted}, id)
        write_output_integer_register({reg_state}, {state_idle})
        exit_critical
        mover = run motion_thread()
      elif typ == {type_movej} or typ == {type_movel}:
        enter_critical
        cmd_type = typ
        cmd_target = [read_input_float_register({reg_t0}), read_input_float_register({reg_t1}), read_input_float_register({reg_t2}), read_input_float_register({reg_t3}), read_input_float_register({reg_t4}), read_input_float_register({reg_t5})]
        cmd_v = read_input_float_register({reg_v})
        cmd_a = read_input_float_register({reg_a})
        cmd_pending = True
        write_output_integer_register({reg_accepted}, id)
        write_output_integer_register({reg_state}, {state_moving})
        exit_critical
      elif typ == {type_set_tcp}:
        set_tcp(p[read_input_float_register({reg_t0}), read_input_float_register({reg_t1}), read_input_float_register({reg_t2}), read_input_float_register({reg_t3}), read_input_float_register({reg_t4}), read_input_float_register({reg_t5})])
        write_output_integer_register({reg_accepted}, id)
        write_output_integer_register({reg_state}, {state_done})
      else:
        write_output_integer_register({reg_accepted}, id)
        write_output_integer_register({reg_state}, {state_error})
      end
    end
    sync()
  end
end
)";

std::string num(int v) {
  return std::to_string(v);
}

}  // namespace

const char* urScriptStateName(std::int32_t state) {
  switch (state) {
    case 0:
      return "idle";
    case 1:
      return "moving";
    case 2:
      return "done";
    case 3:
      return "error";
    default:
      return "unknown";
  }
}

std::vector<std::string> controlInputNames() {
  std::vector<std::string> names = {"input_int_register_" + num(kRegCommandId),
                                    "input_int_register_" + num(kRegCommandType)};
  for (int r = kRegTargetFirst; r <= kRegStopToolDecel; ++r)
    names.push_back("input_double_register_" + num(r));
  return names;
}

std::vector<std::string> controlOutputNames() {
  return {"output_int_register_" + num(kRegAcceptedId), "output_int_register_" + num(kRegState),
          "output_int_register_" + num(kRegSessionToken)};
}

std::string controlScript(std::int32_t sessionToken) {
  auto i = [](auto v) { return std::to_string(static_cast<int>(v)); };
  return substitute(kTemplate, {{"name", kControlScriptName},
                                {"reg_id", num(kRegCommandId)},
                                {"reg_type", num(kRegCommandType)},
                                {"reg_accepted", num(kRegAcceptedId)},
                                {"reg_state", num(kRegState)},
                                {"reg_token", num(kRegSessionToken)},
                                {"reg_t0", num(kRegTargetFirst)},
                                {"reg_t1", num(kRegTargetFirst + 1)},
                                {"reg_t2", num(kRegTargetFirst + 2)},
                                {"reg_t3", num(kRegTargetFirst + 3)},
                                {"reg_t4", num(kRegTargetFirst + 4)},
                                {"reg_t5", num(kRegTargetFirst + 5)},
                                {"reg_v", num(kRegSpeed)},
                                {"reg_a", num(kRegAcceleration)},
                                {"reg_stop_joint", num(kRegStopJointDecel)},
                                {"reg_stop_tool", num(kRegStopToolDecel)},
                                {"token", std::to_string(sessionToken)},
                                {"state_idle", i(UrScriptState::kIdle)},
                                {"state_moving", i(UrScriptState::kMoving)},
                                {"state_done", i(UrScriptState::kDone)},
                                {"state_error", i(UrScriptState::kError)},
                                {"type_movej", i(UrCommandType::kMoveJ)},
                                {"type_movel", i(UrCommandType::kMoveL)},
                                {"type_stop", i(UrCommandType::kStop)},
                                {"type_set_tcp", i(UrCommandType::kSetTcp)}});
}

}  // namespace specscan::devices::ur
