// RTDE protocol: the byte vectors of devices.md 1.1 as fixed expectations (requests, replies, data
// packages), every field type, v1 / v2 layouts, NOT_FOUND / IN_USE, and malformed input: wrong size fields,
// unknown types, truncated packages, wrong data lengths and seeded random garbage.
#include <QtTest>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "devices/ur/rtde_protocol.h"

using namespace specscan;
using core::ErrorCode;
namespace ur = devices::ur;
using ur::RtdeType;
using ur::RtdeValue;

namespace {

/// "00 05 56" -> bytes.
std::string bytes(const char* hex) {
  std::string out;
  std::string digits;
  for (const char* c = hex; *c; ++c) {
    if (*c == ' ') continue;
    digits += *c;
    if (digits.size() == 2) {
      out.push_back(static_cast<char>(std::stoi(digits, nullptr, 16)));
      digits.clear();
    }
  }
  return out;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

template <typename T>
ErrorCode codeOf(const core::Result<T>& r) {
  return r.ok() ? ErrorCode::kInternal : r.error().code;
}

ur::RtdeRecipe recipe(std::uint8_t id, std::vector<std::string> names, std::vector<RtdeType> types) {
  ur::RtdeRecipe r;
  r.id = id;
  r.names = std::move(names);
  r.types = std::move(types);
  return r;
}

}  // namespace

class TestRtdeProtocol : public QObject {
  Q_OBJECT

 private slots:
  void requestVectors() {
    QCOMPARE(ur::encodeRequestProtocolVersion(2), bytes("00 05 56 00 02"));
    QCOMPARE(ur::encodeRequestProtocolVersion(1), bytes("00 05 56 00 01"));
    QCOMPARE(ur::encodeGetUrControlVersion(), bytes("00 03 76"));
    QCOMPARE(ur::encodeControlPackageStart(), bytes("00 03 53"));
    QCOMPARE(ur::encodeControlPackagePause(), bytes("00 03 50"));
    auto o = ur::encodeSetupOutputs(2, 500.0, {"actual_q", "actual_qd"});
    QVERIFY(o.ok());
    QCOMPARE(*o,
             bytes("00 1d 4f 40 7f 40 00 00 00 00 00 61 63 74 75 61 6c 5f 71 2c 61 63 74 75 61 6c 5f 71 64"));
    auto o125 = ur::encodeSetupOutputs(2, 125.0, {"actual_q"});
    QVERIFY(o125.ok());
    QCOMPARE(o125->substr(2, 9), bytes("4f 40 5f 40 00 00 00 00 00"));
    auto o1 = ur::encodeSetupOutputs(1, 0, {"actual_q", "actual_qd"});
    QVERIFY(o1.ok());
    QCOMPARE(*o1, bytes("00 15 4f") + "actual_q,actual_qd");
    auto i = ur::encodeSetupInputs({"speed_slider_mask"});
    QVERIFY(i.ok());
    QCOMPARE(*i, bytes("00 14 49") + "speed_slider_mask");
  }

  void dataPackageVectors() {
    const auto mask = recipe(1, {"speed_slider_mask"}, {RtdeType::kUint32});
    auto d = ur::encodeDataPackage(2, mask, {RtdeValue(std::uint32_t{1})});
    QVERIFY(d.ok());
    QCOMPARE(*d, bytes("00 08 55 01 00 00 00 01"));
    const auto two = recipe(1, {"input_int_register_24", "input_double_register_24"},
                            {RtdeType::kInt32, RtdeType::kDouble});
    auto d2 = ur::encodeDataPackage(2, two, {RtdeValue(std::int32_t{7}), RtdeValue(0.5)});
    QVERIFY(d2.ok());
    QCOMPARE(*d2, bytes("00 10 55 01 00 00 00 07 3f e0 00 00 00 00 00 00"));
    // v1: no recipe id.
    auto d1 = ur::encodeDataPackage(1, mask, {RtdeValue(std::uint32_t{1})});
    QVERIFY(d1.ok());
    QCOMPARE(*d1, bytes("00 07 55 00 00 00 01"));
    // Type mismatch names the field.
    auto bad = ur::encodeDataPackage(2, two, {RtdeValue(0.5), RtdeValue(0.5)});
    QCOMPARE(codeOf(bad), ErrorCode::kInvalidArgument);
    QVERIFY(contains(bad.error().message, "input_int_register_24"));
    QCOMPARE(codeOf(ur::encodeDataPackage(2, two, {RtdeValue(0.5)})), ErrorCode::kInvalidArgument);
  }

  void timestampAndJoints57Bytes() {
    // The URCL v2 vector layout: recipe id + timestamp + actual_q = 57 payload bytes.
    const auto r = recipe(1, {"timestamp", "actual_q"}, {RtdeType::kDouble, RtdeType::kVector6d});
    const std::array<double, 6> q = {-1.6007, -1.7271, -2.203, -0.808, 1.5951, -0.031};
    auto frame = ur::encodeDataPackage(2, r, {RtdeValue(16854.1919), RtdeValue(q)});
    QVERIFY(frame.ok());
    QCOMPARE(frame->size(), std::size_t{60});
    auto d = ur::decodeDataPackage(2, frame->substr(3), r);
    QVERIFY2(d.ok(), d.ok() ? "" : d.error().toString().c_str());
    QCOMPARE(d->recipeId, std::uint8_t{1});
    QCOMPARE(std::get<double>(d->values[0]), 16854.1919);
    const auto joints = std::get<std::array<double, 6>>(d->values[1]);
    QCOMPARE(joints[2], -2.203);
    // Timestamp 16412.206 as big-endian f64 starts 40 d0 07 0d.
    auto t = ur::encodeDataPackage(1, recipe(0, {"timestamp"}, {RtdeType::kDouble}), {RtdeValue(16412.206)});
    QVERIFY(t.ok());
    QCOMPARE(t->substr(3, 4), bytes("40 d0 07 0d"));
  }

  void everyFieldType() {
    const auto r = recipe(7, {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j"},
                          {RtdeType::kBool, RtdeType::kUint8, RtdeType::kUint32, RtdeType::kUint64,
                           RtdeType::kInt32, RtdeType::kDouble, RtdeType::kVector3d, RtdeType::kVector6d,
                           RtdeType::kVector6Int32, RtdeType::kVector6Uint32});
    std::vector<RtdeValue> values = {true,
                                     std::uint8_t{200},
                                     std::uint32_t{0xdeadbeef},
                                     std::uint64_t{0x0102030405060708ull},
                                     std::int32_t{-1},
                                     -0.25,
                                     std::array<double, 3>{1, 2, 3},
                                     std::array<double, 6>{1, 2, 3, 4, 5, 6},
                                     std::array<std::int32_t, 6>{-1, -2, 3, 4, 5, -6},
                                     std::array<std::uint32_t, 6>{1, 2, 3, 4, 5, 4000000000u}};
    auto frame = ur::encodeDataPackage(2, r, values);
    QVERIFY(frame.ok());
    QCOMPARE(frame->size(), std::size_t{3 + 1 + 1 + 1 + 4 + 8 + 4 + 8 + 24 + 48 + 24 + 24});
    // int32 -1 on the wire.
    QCOMPARE(frame->substr(3 + 1 + 1 + 1 + 4 + 8, 4), bytes("ff ff ff ff"));
    QCOMPARE(frame->substr(3 + 1 + 1 + 1 + 4, 8), bytes("01 02 03 04 05 06 07 08"));
    auto d = ur::decodeDataPackage(2, frame->substr(3), r);
    QVERIFY(d.ok());
    QVERIFY(d->values == values);
    // Bool: any non-zero byte is true.
    auto b = ur::decodeDataPackage(1, bytes("05"), recipe(0, {"x"}, {RtdeType::kBool}));
    QVERIFY(b.ok() && std::get<bool>(b->values[0]));
    for (RtdeType t : r.types) QCOMPARE(ur::parseRtdeTypeName(ur::rtdeTypeName(t)).value(), t);
  }

  void replies() {
    QCOMPARE(ur::decodeProtocolVersionReply(bytes("01")).value(), true);
    QCOMPARE(ur::decodeProtocolVersionReply(bytes("00")).value(), false);
    QCOMPARE(codeOf(ur::decodeProtocolVersionReply("")), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::decodeProtocolVersionReply(bytes("01 01"))), ErrorCode::kCorruptData);
    QCOMPARE(ur::decodeAcceptedReply(bytes("01")).value(), true);
    QCOMPARE(ur::decodeAcceptedReply(bytes("00")).value(), false);
    auto v = ur::decodeUrControlVersionReply(bytes("00000005 0000000c 00000002 00000000"));
    QVERIFY(v.ok());
    QCOMPARE(v->toString(), std::string("5.12.2.0"));
    QVERIFY(v->isESeries());
    auto v58 = ur::decodeUrControlVersionReply(bytes("00000005 00000008 00000000 00000000"));
    QCOMPARE(v58->toString(), std::string("5.8.0.0"));
    QCOMPARE(codeOf(ur::decodeUrControlVersionReply(bytes("00000005 0000000c"))), ErrorCode::kCorruptData);
  }

  void setupReplies() {
    const std::vector<std::string> names = {"actual_q", "actual_qd"};
    auto v2 = ur::decodeSetupOutputsReply(2, bytes("01") + "VECTOR6D,VECTOR6D", names);
    QVERIFY(v2.ok());
    QCOMPARE(v2->id, std::uint8_t{1});
    QCOMPARE(v2->types[1], RtdeType::kVector6d);
    QCOMPARE(v2->dataSize(), std::size_t{96});
    auto v1 = ur::decodeSetupOutputsReply(1, "VECTOR6D,VECTOR6D", names);
    QVERIFY(v1.ok());
    QCOMPARE(v1->id, std::uint8_t{0});
    auto nf2 = ur::decodeSetupOutputsReply(2, bytes("00") + "VECTOR6D,NOT_FOUND", names);
    QCOMPARE(codeOf(nf2), ErrorCode::kNotFound);
    QVERIFY(contains(nf2.error().message, "'actual_qd'"));
    QVERIFY(contains(nf2.error().message, "NOT_FOUND"));
    auto nf1 = ur::decodeSetupOutputsReply(1, "NOT_FOUND,VECTOR6D", names);
    QCOMPARE(codeOf(nf1), ErrorCode::kNotFound);
    QVERIFY(contains(nf1.error().message, "'actual_q'"));
    auto inUse = ur::decodeSetupInputsReply(bytes("00") + "INT32,IN_USE",
                                            {"input_int_register_24", "input_int_register_25"});
    QCOMPARE(codeOf(inUse), ErrorCode::kDeviceError);
    QVERIFY(contains(inUse.error().message, "'input_int_register_25'"));
    QVERIFY(contains(inUse.error().message, "IN_USE"));
    auto in = ur::decodeSetupInputsReply(bytes("02") + "UINT32,DOUBLE",
                                         {"speed_slider_mask", "speed_slider_fraction"});
    QVERIFY(in.ok());
    QCOMPARE(in->id, std::uint8_t{2});
    // Wrong count, unknown type, empty, refused id.
    QCOMPARE(codeOf(ur::decodeSetupOutputsReply(2, bytes("01") + "VECTOR6D", names)),
             ErrorCode::kCorruptData);
    auto unknown = ur::decodeSetupOutputsReply(2, bytes("01") + "VECTOR6D,FLOAT128", names);
    QCOMPARE(codeOf(unknown), ErrorCode::kCorruptData);
    QVERIFY(contains(unknown.error().message, "FLOAT128"));
    QCOMPARE(codeOf(ur::decodeSetupOutputsReply(2, "", names)), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::decodeSetupInputsReply("", names)), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::decodeSetupOutputsReply(2, bytes("00") + "VECTOR6D,VECTOR6D", names)),
             ErrorCode::kDeviceError);
  }

  void textMessages() {
    ur::RtdeTextMessage m;
    m.message = "hello";
    m.source = "rtde";
    m.level = ur::RtdeMessageLevel::kWarning;
    const std::string v2 = ur::encodeTextMessage(2, m);
    QCOMPARE(v2, bytes("00 0f 4d 05") + "hello" + bytes("04") + "rtde" + bytes("02"));
    auto d2 = ur::decodeTextMessage(2, v2.substr(3));
    QVERIFY(d2.ok());
    QCOMPARE(d2->message, std::string("hello"));
    QCOMPARE(d2->source, std::string("rtde"));
    QCOMPARE(d2->level, ur::RtdeMessageLevel::kWarning);
    auto d1 = ur::decodeTextMessage(1, bytes("01") + "Data too slow");
    QVERIFY(d1.ok());
    QCOMPARE(d1->level, ur::RtdeMessageLevel::kError);
    QCOMPARE(d1->message, std::string("Data too slow"));
    // Malformed: lengths past the end, bad level, trailing bytes, empty.
    QCOMPARE(codeOf(ur::decodeTextMessage(2, bytes("09") + "abc")), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::decodeTextMessage(2, bytes("01") + "a" + bytes("00 07"))), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::decodeTextMessage(2, bytes("01") + "a" + bytes("00 02 00"))),
             ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::decodeTextMessage(2, "")), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::decodeTextMessage(1, "")), ErrorCode::kCorruptData);
  }

  void badNames() {
    QCOMPARE(codeOf(ur::encodeSetupOutputs(2, 125, {})), ErrorCode::kInvalidArgument);
    QCOMPARE(codeOf(ur::encodeSetupOutputs(2, 125, {""})), ErrorCode::kInvalidArgument);
    QCOMPARE(codeOf(ur::encodeSetupOutputs(2, 125, {"a,b"})), ErrorCode::kInvalidArgument);
    QCOMPARE(codeOf(ur::encodeSetupOutputs(2, 0, {"actual_q"})), ErrorCode::kInvalidArgument);
    QCOMPARE(codeOf(ur::encodeSetupOutputs(2, std::nan(""), {"actual_q"})), ErrorCode::kInvalidArgument);
    QCOMPARE(codeOf(ur::encodeSetupOutputs(3, 125, {"actual_q"})), ErrorCode::kInvalidArgument);
    std::vector<std::string> many(200, "output_double_register_24");
    auto tooLong = ur::encodeSetupOutputs(2, 125, many);
    QCOMPARE(codeOf(tooLong), ErrorCode::kInvalidArgument);
    QVERIFY(contains(tooLong.error().message, "2048"));
    QCOMPARE(codeOf(ur::encodeSetupInputs({"speed\nslider"})), ErrorCode::kInvalidArgument);
  }

  void variableTable() {
    QCOMPARE(ur::rtdeVariableType("actual_q", false).value(), RtdeType::kVector6d);
    QCOMPARE(ur::rtdeVariableType("robot_mode", false).value(), RtdeType::kInt32);
    QCOMPARE(ur::rtdeVariableType("runtime_state", false).value(), RtdeType::kUint32);
    QCOMPARE(ur::rtdeVariableType("output_int_register_47", false).value(), RtdeType::kInt32);
    QVERIFY(!ur::rtdeVariableType("output_int_register_48", false));
    QVERIFY(!ur::rtdeVariableType("output_int_register_024", false));
    QCOMPARE(ur::rtdeVariableType("input_double_register_24", true).value(), RtdeType::kDouble);
    QVERIFY(!ur::rtdeVariableType("input_double_register_24", false));
    QCOMPARE(ur::rtdeVariableType("speed_slider_fraction", true).value(), RtdeType::kDouble);
    QVERIFY(!ur::rtdeVariableType("no_such_variable", false));
  }

  void streamParserChunks() {
    std::string stream = bytes("00 04 56 01") + bytes("00 13 76 00000005 0000000c 00000002 00000000") +
                         bytes("00 04 53 01") + bytes("00 08 55 01 00 00 00 01");
    // Byte by byte.
    ur::RtdeStreamParser p;
    std::vector<ur::RtdePackage> got;
    for (char c : stream) {
      p.feed(&c, 1);
      for (;;) {
        auto n = p.next();
        QVERIFY(n.ok());
        if (!n->has_value()) break;
        got.push_back(**n);
      }
    }
    QCOMPARE(got.size(), std::size_t{4});
    QCOMPARE(got[0].type, std::uint8_t{'V'});
    QCOMPARE(got[0].payload, bytes("01"));
    QCOMPARE(got[1].payload.size(), std::size_t{16});
    QCOMPARE(got[3].payload, bytes("01 00 00 00 01"));
    QVERIFY(p.finish().ok());
    // All at once.
    ur::RtdeStreamParser q;
    q.feed(stream);
    int count = 0;
    while (auto n = q.next()) {
      if (!n->has_value()) break;
      ++count;
    }
    QCOMPARE(count, 4);
    // A header-only package (size 3) is fine.
    ur::RtdeStreamParser h;
    h.feed(bytes("00 03 53"));
    auto hp = h.next();
    QVERIFY(hp.ok() && hp->has_value() && (*hp)->payload.empty());
  }

  void streamParserErrors() {
    for (const char* hex : {"00 00 55", "00 01 55", "00 02 55"}) {
      ur::RtdeStreamParser p;
      p.feed(bytes(hex));
      auto n = p.next();
      QCOMPARE(codeOf(n), ErrorCode::kCorruptData);
      QVERIFY(contains(n.error().message, "size field"));
      QVERIFY(p.failed());
      p.feed(bytes("00 03 53"));
      QVERIFY(!p.next().ok());  // stays failed: the stream is out of step
    }
    ur::RtdeStreamParser u;
    u.feed(bytes("00 04 42 00"));
    auto un = u.next();
    QCOMPARE(codeOf(un), ErrorCode::kUnsupportedFormat);
    QVERIFY(contains(un.error().message, "0x42"));
    // The "unknown type" vector of URCL's parser test has type 0x00.
    ur::RtdeStreamParser z;
    z.feed(bytes("00 05 00 01 02"));
    QCOMPARE(codeOf(z.next()), ErrorCode::kUnsupportedFormat);
    // Truncated: a size of 0x1d with fewer bytes.
    ur::RtdeStreamParser t;
    t.feed(bytes("00 1d 4f 40 7f 40"));
    auto tn = t.next();
    QVERIFY(tn.ok() && !tn->has_value());
    auto end = t.finish();
    QCOMPARE(codeOf(end), ErrorCode::kCorruptData);
    QVERIFY(contains(end.error().message, "truncated"));
    ur::RtdeStreamParser one;
    one.feed(bytes("00"));
    QCOMPARE(codeOf(one.finish()), ErrorCode::kCorruptData);
    // URCL's inconsistent setup-outputs vector (size 0x11, 19 bytes): the parser takes 17 and then sees the
    // rest as the start of a package (no crash, no bogus success).
    ur::RtdeStreamParser c;
    c.feed(bytes("00 11 4f 01 55 49 4e 54 33 32 2c 44 4f 55 42 4c 45 00 00"));
    auto first = c.next();
    QVERIFY(first.ok() && first->has_value());
    QCOMPARE((*first)->payload.size(), std::size_t{14});
    auto second = c.next();
    QVERIFY(second.ok() && !second->has_value());
    QCOMPARE(codeOf(c.finish()), ErrorCode::kCorruptData);
  }

  void dataPackageMalformed() {
    const auto r = recipe(1, {"timestamp", "actual_q"}, {RtdeType::kDouble, RtdeType::kVector6d});
    QCOMPARE(codeOf(ur::decodeDataPackage(2, "", r)), ErrorCode::kCorruptData);
    auto wrongId = ur::decodeDataPackage(2, bytes("02") + std::string(56, '\0'), r);
    QCOMPARE(codeOf(wrongId), ErrorCode::kCorruptData);
    QVERIFY(contains(wrongId.error().message, "recipe 2"));
    auto shortPkg = ur::decodeDataPackage(2, bytes("01") + std::string(55, '\0'), r);
    QCOMPARE(codeOf(shortPkg), ErrorCode::kCorruptData);
    QVERIFY(contains(shortPkg.error().message, "55"));
    QCOMPARE(codeOf(ur::decodeDataPackage(2, bytes("01") + std::string(57, '\0'), r)),
             ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::decodeDataPackage(1, std::string(55, '\0'), r)), ErrorCode::kCorruptData);
    QVERIFY(ur::decodeDataPackage(1, std::string(56, '\0'), r).ok());
  }

  void requestDecoders() {
    auto v = ur::decodeProtocolVersionRequest(bytes("00 02"));
    QVERIFY(v.ok() && *v == 2);
    QCOMPARE(codeOf(ur::decodeProtocolVersionRequest(bytes("02"))), ErrorCode::kCorruptData);
    auto o = ur::decodeSetupOutputsRequest(2, bytes("40 7f 40 00 00 00 00 00") + "actual_q,actual_qd");
    QVERIFY(o.ok());
    QCOMPARE(o->frequencyHz, 500.0);
    QCOMPARE(o->names.size(), std::size_t{2});
    QCOMPARE(codeOf(ur::decodeSetupOutputsRequest(2, bytes("40 7f"))), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::decodeSetupOutputsRequest(1, "a,,b")), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::decodeSetupInputsRequest("")), ErrorCode::kCorruptData);
  }

  void seededGarbage() {
    // Random bytes and mutated valid streams: every call returns packages or a clean error, never crashes.
    std::mt19937 rng(20261213);
    const auto r = recipe(1, {"timestamp", "robot_mode"}, {RtdeType::kDouble, RtdeType::kInt32});
    const std::string valid = bytes("00 04 56 01") + bytes("00 10 55 01 40 d0 07 0d 2f 1a 9f be 00 00 00 07");
    int packages = 0;
    int errors = 0;
    for (int round = 0; round < 3000; ++round) {
      std::string data = valid + valid;
      const int mutations = 1 + static_cast<int>(rng() % 4);
      for (int m = 0; m < mutations; ++m) data[rng() % data.size()] = static_cast<char>(rng() & 0xff);
      if (round % 3 == 0) {
        data.resize(rng() % 64);
        for (char& c : data) c = static_cast<char>(rng() & 0xff);
      }
      ur::RtdeStreamParser p;
      std::size_t pos = 0;
      while (pos < data.size()) {
        const std::size_t chunk = std::min<std::size_t>(1 + rng() % 7, data.size() - pos);
        p.feed(data.data() + pos, chunk);
        pos += chunk;
        for (;;) {
          auto n = p.next();
          if (!n) {
            ++errors;
            break;
          }
          if (!n->has_value()) break;
          ++packages;
          const ur::RtdePackage& pkg = **n;
          (void)ur::decodeDataPackage(2, pkg.payload, r);
          (void)ur::decodeDataPackage(1, pkg.payload, r);
          (void)ur::decodeTextMessage(2, pkg.payload);
          (void)ur::decodeTextMessage(1, pkg.payload);
          (void)ur::decodeSetupOutputsReply(2, pkg.payload, r.names);
          (void)ur::decodeSetupInputsReply(pkg.payload, r.names);
          (void)ur::decodeUrControlVersionReply(pkg.payload);
          (void)ur::decodeSetupOutputsRequest(2, pkg.payload);
        }
        if (p.failed()) break;
      }
      (void)p.finish();
    }
    QVERIFY(packages > 0);
    QVERIFY(errors > 0);
  }
};

QTEST_GUILESS_MAIN(TestRtdeProtocol)
#include "tst_rtde_protocol.moc"
